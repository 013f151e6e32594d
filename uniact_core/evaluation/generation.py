"""``uniact eval generation``: the Table 1 analog on a UniAct dataset's test split.

Rows per condition modality (by default every one the registry has that the dataset has test
clips of; the core names none — each modality's tokenizer supplies its hooks):

* **ground truth** — the test motions themselves (the ceiling of every metric);
* **retrieval** — the nearest *training* clip by the instruction (text: sentence embedding; other
  modalities: their tokenizer's ``retrieval_key`` — music: mean librosa features; by default the
  histogram of the instruction's codes, e.g. trajectory headings) — the simplest honest baseline;
* one row per generator given with ``--model NAME=DIR`` (ours, and ablations trained the same way).

Metrics: FID (generated vs ground-truth test features), Diversity, R-precision top-1/2/3 and
MM-Dist (text features for text; for music and trajectory the ground-truth motion's features
stand in for the instruction, as in the paper), root error for trajectories (the root path implied
by the stance feet, :mod:`uniact_core.odometry`, against the target path, both started at the same
pose), Genre for music, Multimodality for text (the first ``mm_instructions`` instructions generated
``mm_repeats`` times each; HumanML3D uses 100 × 30, too many for a CPU), and, with ``--tracker``,
the success rate in MuJoCo. Random batches are replicated ``--replications`` times: mean ± 95%
interval.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.dataset import Dataset
from uniact_core.errors import UniactInputError
from uniact_core.evaluation import metrics
from uniact_core.motion import MotionClip
from uniact_core.odometry import kinematic_root
from uniact_core.provenance import provenance
from uniact_core.resume import ResumableRun, file_digest
from uniact_core.rotations import yaw_of


def evaluated_modalities(vocab, target: str) -> tuple[str, ...]:
    """The condition modalities a generator takes, other than its target (the default rows)."""
    return tuple(m for m in vocab.conditions if m != target)


def held_out_sets(vocab, names: tuple[str, ...]) -> dict[str, tuple[str, list[dict[str, Any]]]]:
    """``{name: (modality, entries)}`` of the held-out instruction sets the condition plugins ship
    (:meth:`~uniact_core.tokenizer.ModalityTokenizer.held_out_sets`); an unknown name is an input error."""
    offered = {}
    for modality in vocab.conditions:
        for name, entries in vocab.tokenizer(modality).held_out_sets().items():
            offered.setdefault(name, (modality, entries))
    unknown = [n for n in names if n not in offered]
    if unknown:
        raise UniactInputError(f"no held-out set {unknown[0]!r}; the plugins ship: {', '.join(sorted(offered)) or 'none'}")
    return {n: offered[n] for n in names}


@dataclass
class Case:
    """One test instruction and its ground truth."""

    record: Any
    motion: MotionClip
    text: str | None = None
    target_path: np.ndarray | None = None  # [N, 2] root path at 30 fps (trajectory clips)
    start_yaw: float = 0.0
    genre: str | None = None
    raw: Any = None  # the condition as the tokenizer takes it (its clip_scores hook scores motions against it)


def test_cases(dataset: Dataset, modality: str, limit: int, seconds: float, seed: int, tokenizer) -> list[Case]:
    """Test clips of ``modality``: a timed condition (a token rate) cut to ``seconds``, an untimed one
    (text) whole; a condition with a path to follow (``target_path``) keeps it for the root error."""
    records = dataset.select(modality, "test")
    picks = sorted(np.random.default_rng(seed).permutation(len(records))[:limit].tolist())
    cases = []
    for i in picks:
        record = records[i]
        clip = dataset.motion(record)
        n = int(seconds * clip.fps) if tokenizer.token_rate is not None else clip.num_frames
        clip = MotionClip(clip.dof_pos[:n], clip.fps, None if clip.root_pos is None else clip.root_pos[:n],
                          None if clip.root_quat is None else clip.root_quat[:n], meta={"id": record.id})  # fmt: skip
        case = Case(record, clip, text=record.texts[0] if record.texts else None, genre=record.labels.get("genre"))
        inputs = tokenizer.dataset_inputs(dataset, record)
        case.raw = case.text if tokenizer.is_text else (inputs[0] if inputs else None)
        path = tokenizer.target_path(inputs[0]) if inputs and not tokenizer.is_text else None
        if path is not None:
            case.target_path = np.asarray(path, dtype=np.float64)[:n, :2]
            case.start_yaw = float(yaw_of(clip.root_quat[0])) if clip.root_quat is not None else 0.0
        cases.append(case)
    return cases


# -- generation ------------------------------------------------------------------------------------


def generate_for(generator, modality: str, case: Case, dataset: Dataset, seed: int, seconds: float,
                 temperature: float | None = None, guidance: float | None = None, search: int = 1,
                 search_horizon: float = 0.0) -> MotionClip:  # fmt: skip
    from uniact_core.generator.pipeline import EmptyMotionError, generate
    from uniact_core.generator.sampling import Sampling
    from uniact_core.generator.search import Search

    tokenizer = generator.vocab.tokenizer(modality)
    raw = case.text if tokenizer.is_text else case.raw if case.raw is not None else tokenizer.dataset_inputs(dataset, case.record)[0]
    sampling = Sampling(seed=seed, guidance=guidance) if temperature is None else Sampling(temperature=temperature, seed=seed, guidance=guidance)
    try:
        guided = Search(search, {modality: raw}, horizon=search_horizon) if search > 1 else None  # verifier-guided decoding
        return generate(generator, {modality: tokenizer.encode(raw)}, chunk=4, seconds=seconds, sampling=sampling, search=guided)
    except EmptyMotionError:  # the model ended at once: an empty motion is scored as the default stance
        from uniact_core.robot import g1

        target = generator.vocab.tokenizer(generator.spec.target_modality)
        return MotionClip(np.tile(g1().default_pos, (target.downsample, 1)), target.feature_fps)


def retrieval_baseline(dataset: Dataset, modality: str, cases: list[Case], evaluator, vocab) -> list[MotionClip]:
    """The nearest training clip by instruction, cut to the test clip's length."""
    train = dataset.select(modality, "train")
    tokenizer = vocab.tokenizer(modality)
    if tokenizer.is_text:  # the evaluator's own sentence embedding
        keys = evaluator.text_features([r.texts[0] for r in train])
        queries = evaluator.text_features([c.text for c in cases])
    else:
        train = [r for r in train if tokenizer.dataset_inputs(dataset, r)]
        keys = np.stack([tokenizer.retrieval_key(dataset, r) for r in train])
        queries = np.stack([tokenizer.retrieval_key(dataset, c.record) for c in cases])
        scale = keys.std(axis=0) + 1e-6  # every feature counts alike (a histogram is unchanged in ranking)
        keys, queries = keys / scale, queries / scale
    nearest = metrics.euclidean_distance_matrix(queries, keys).argmin(axis=1)
    out = []
    for case, j in zip(cases, nearest):
        clip = dataset.motion(train[int(j)])
        out.append(MotionClip(clip.dof_pos[: max(case.motion.num_frames, 2)], clip.fps))
    return out


# -- scoring ---------------------------------------------------------------------------------------


def _resample_path(path: np.ndarray, fps: float, new_fps: float) -> np.ndarray:
    t = np.arange(len(path)) / fps
    new_t = np.arange(round(t[-1] * new_fps) + 1) / new_fps
    return np.stack([np.interp(new_t, t, path[:, k]) for k in range(path.shape[1])], axis=1)


def odometry_path(clip: MotionClip, case: Case) -> np.ndarray:
    """The root path ``[N, 2]`` at 30 fps that the motion's stance feet imply, started at the target's start pose."""
    root, _ = kinematic_root(clip.resample(30.0).dof_pos, start_xy=case.target_path[0], start_yaw=case.start_yaw)
    return root[:, :2]


def root_error(clip: MotionClip, case: Case) -> float:
    root = odometry_path(clip, case)
    n = min(len(root), len(case.target_path))
    return metrics.root_rmse(root[:n], case.target_path[:n])


def path_scores(cases: list[Case], motions: list[MotionClip], seed: int) -> dict[str, Any]:
    """Root error (foot odometry) ± bootstrap interval, and whether the walks turn as the targets do:
    the Pearson r of the net heading change of each target path and of the motion's odometry path
    (:func:`~uniact_core.evaluation.metrics.net_heading_change`), and the mean absolute net turns."""
    paths = [odometry_path(m, c) for m, c in zip(motions, cases)]
    errors = []
    for path, case in zip(paths, cases):
        n = min(len(path), len(case.target_path))
        errors.append(metrics.root_rmse(path[:n], case.target_path[:n]))
    # the target cut to the motion's length: a walk is judged on the part it had time to walk
    target = np.array([metrics.net_heading_change(c.target_path[: len(p)], 30.0) for p, c in zip(paths, cases)])
    made = np.array([metrics.net_heading_change(p, 30.0) for p in paths])
    out: dict[str, Any] = {"root_error_m": _pm(metrics.bootstrap_mean(errors, seed=seed))}
    if len(cases) >= 3:
        out["turn_r"] = _pm(metrics.bootstrap(lambda idx: metrics.pearson(target[idx], made[idx]), len(cases), seed=seed))
    out["turn_abs_deg"] = _pm(metrics.bootstrap_mean(np.degrees(np.abs(made)), seed=seed))
    out["target_turn_abs_deg"] = float(np.degrees(np.abs(target)).mean())
    return out


def _genre_score_of(features: np.ndarray, genres: np.ndarray, idx: np.ndarray) -> float:
    """The Genre score of the distinct clips among ``idx``: a clip drawn twice would pair with itself
    at distance 0 and inflate the same-genre closeness. NaN where a resample has too few genres."""
    idx = np.unique(idx)
    try:
        return metrics.genre_score(features[idx], genres[idx])
    except ValueError:
        return float("nan")


def _pm(rep: metrics.Replicated) -> list[float]:
    return [float(rep.mean), float(rep.interval)]


def success_criterion(tokenizer, case: Case) -> str:
    """The paper's criterion for a condition: a path to follow is judged by the root error, an
    untimed instruction (text) by the tracked pose, any other (music) by staying up."""
    if case.target_path is not None:
        return "path"
    return "pose" if tokenizer.token_rate is None else "upright"


def tracked_success(criterion: str, case: Case, motion: MotionClip, tracker) -> bool:
    """The paper's success criterion (:func:`success_criterion`) for one motion run through ``tracker`` in MuJoCo, and the
    robot must have *performed* the generated motion (:func:`uniact_core.sim.metrics.performed`:
    no fall, MPJPE against it < 8 cm), not merely stayed up."""
    from uniact_core.sim.metrics import metrics as tracking_metrics
    from uniact_core.sim.metrics import performed

    ref = motion.resample(tracker.control_hz)
    result = tracker.run(ref)
    fidelity = float(tracking_metrics(result, ref)["mpjpe_cm"])  # over the frames it tracked
    if not performed(result.fell, fidelity):
        return False
    mpjpe = metrics.mpjpe_clips(result.as_clip(50.0), motion) if criterion == "pose" else None
    rmse = None
    if criterion == "path":  # the robot's path, started where the target starts
        robot = result.root_pos[:, :2] - result.root_pos[0, :2] + case.target_path[0]
        target = _resample_path(case.target_path, 30.0, 50.0)
        n = min(len(robot), len(target))
        rmse = metrics.root_rmse(robot[:n], target[:n])
    return bool(metrics.is_success(criterion, result.fell, mpjpe=mpjpe, rmse=rmse))


def score(tokenizer, cases: list[Case], motions: list[MotionClip], gt_features: np.ndarray, evaluator,
          replications: int, seed: int, successes: list[bool] | None) -> dict[str, Any]:  # fmt: skip
    features = evaluator.motion_features(motions)
    query = evaluator.text_features([c.text for c in cases]) if tokenizer.is_text else gt_features
    batch = min(32, len(cases))

    def random_metrics(s: int) -> dict[str, Any]:
        r = metrics.r_precision(query, features, batch_size=batch, seed=s)
        return {"diversity": metrics.diversity(features, n_pairs=300, seed=s), "r1": r[0], "r2": r[1], "r3": r[2]}

    rep = metrics.replicate(random_metrics, n=replications, seed=seed)
    row: dict[str, Any] = {k: [float(v.mean), float(v.interval)] for k, v in rep.items()}
    row["fid"] = metrics.fid(features, gt_features)
    row["mm_dist"] = metrics.mm_dist(query, features)
    if all(c.target_path is not None for c in cases):
        row.update(path_scores(cases, motions, seed))
    scores = [tokenizer.clip_scores(c.raw, m) if c.raw is not None else {} for c, m in zip(cases, motions)]
    for key in sorted(set().union(*scores)):
        # a clip without the score (music in which the beat tracker found no beat) is left out, and said so
        values = [d[key] for d in scores if key in d]
        row[key] = _pm(metrics.bootstrap_mean(values, seed=seed))
        if len(values) < len(cases):
            row[f"{key}_clips"] = len(values)
    if all(c.genre is not None for c in cases):  # clips labelled with a genre (music)
        x, genres = np.asarray(features), np.array([c.genre for c in cases])
        row["genre"] = _pm(metrics.bootstrap(lambda idx: _genre_score_of(x, genres, idx), len(cases), seed=seed))
    if successes is not None:
        row["success_pct"] = metrics.success_rate(successes)
    return row


def evaluate_generation(
    data: str | Path,
    models: dict[str, str | Path],
    evaluator_dir: str | Path | None = None,
    clips: int = 64,
    seconds: float = 10.0,
    replications: int = 20,
    seed: int = 0,
    tracker: str | dict[str, str] | None = None,
    modalities: tuple[str, ...] | None = None,
    progress: Callable[[str], None] = print,
    registry=None,
    resume: bool = True,
    mm_instructions: int = 10,
    mm_repeats: int = 5,
    held_out: tuple[str, ...] = (),
    held_out_template: bool = True,
    guidance: float | None = None,
    search: int = 1,
    search_horizon: float = 0.0,
) -> dict[str, Any]:
    from uniact_core.evaluation.commands import default_evaluator_dir
    from uniact_core.evaluation.evaluator import Evaluator
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.plugins import get_registry
    from uniact_core.vocabulary import build_vocabulary

    dataset = Dataset(data)
    evaluator = Evaluator.load(evaluator_dir or default_evaluator_dir())
    registry = registry or get_registry()
    vocab = build_vocabulary("substitute", registry)
    generators = {name: MotionGenerator.load(path, registry=registry) for name, path in models.items()}
    first = next(iter(generators.values()))
    if not modalities:
        modalities = evaluated_modalities(first.vocab, first.spec.target_modality)
    modalities = tuple(m for m in modalities if m != "none")  # `--modalities none`: the held-out sets only
    sets = held_out_sets(first.vocab, held_out)
    # one tracker for every modality, or per modality ({"": default, "trajectory": "twist2"}): each
    # modality tracked by the tracker that suits it
    per_modality = tracker if isinstance(tracker, dict) else ({"": tracker} if tracker else {})
    robots = {m: registry.tracker(name) for m, name in per_modality.items()}
    robot = robots.get("")
    result: dict[str, Any] = {"config": {"data": str(data), "models": {k: str(v) for k, v in models.items()}, "clips": clips,
                                         "seconds": seconds, "replications": replications, "seed": seed, "tracker": tracker,
                                         "mm_instructions": mm_instructions, "mm_repeats": mm_repeats,
                                         "held_out": list(held_out)},
                              "made": provenance(), "cases": {}, "tables": {}}  # fmt: skip
    if guidance is not None:  # every generator samples with classifier-free guidance (unset: the key is absent, as before)
        result["config"]["guidance"] = guidance
    if search > 1:  # verifier-guided decoding, N candidates per chunk (1: the key is absent, as before)
        result["config"]["search"] = search
        if search_horizon:
            result["config"]["search_horizon"] = search_horizon
    identity = {**result["config"], "dataset": file_digest(Path(data) / "index.json"),
                "weights": {k: file_digest(Path(v) / "generator.json") for k, v in models.items()},
                "tracker_weights": ({m: r.weights() for m, r in robots.items()} if isinstance(tracker, dict)
                                    else robot.weights() if robot else None),
                "held_out_sets": {n: entries for n, (_, entries) in sets.items()}}  # an edited set is generated afresh  # fmt: skip
    run = ResumableRun("eval-generation", identity, keep=resume)
    # outside the identity: the template-wording row only adds pieces under keys of its own, so runs
    # with and without it share every finished generation
    result["config"]["held_out_template"] = held_out_template
    if guidance is None:  # what each generator samples with then: its recorded default, per modality
        defaults = {name: dict(g.spec.default_guidance) for name, g in generators.items() if g.spec.default_guidance}
        if defaults:
            result["config"]["default_guidance"] = defaults
    for modality in modalities:
        tokenizer = vocab.tokenizer(modality)
        cases = test_cases(dataset, modality, clips, seconds, seed, tokenizer)
        if len(cases) < 4:
            progress(f"{modality}: only {len(cases)} test clips, skipped")
            continue
        result["cases"][modality] = len(cases)
        gt = [c.motion for c in cases]
        gt_features = evaluator.motion_features(gt)
        rows = {"ground truth": gt}
        if dataset.select(modality, "train"):
            rows["retrieval"] = retrieval_baseline(dataset, modality, cases, evaluator, vocab)
        else:  # a test-only set (one held-out source): nothing to retrieve from
            progress(f"{modality}: no training clips in {data}, so no retrieval row")
        multimodal: dict[str, np.ndarray] = {}  # row → [instructions, repeats, D] features
        for name, generator in generators.items():
            made = []
            for i, case in enumerate(cases):
                made.append(run.motion(f"{modality}/{name}/{i}",
                                       lambda: generate_for(generator, modality, case, dataset, seed + i, seconds, guidance=guidance, search=search, search_horizon=search_horizon)))  # noqa: B023
            progress(f"{modality}: generated {len(made)} clips with {name}")
            rows[name] = made
            if tokenizer.is_text and mm_repeats >= 2:  # HumanML3D's Multimodality: text only
                repeats = []
                for i, case in enumerate(cases[:mm_instructions]):
                    again = [made[i]]
                    for r in range(1, mm_repeats):
                        make = lambda: generate_for(generator, modality, case, dataset, seed + i + 7919 * r, seconds, guidance=guidance, search=search, search_horizon=search_horizon)  # noqa: B023
                        again.append(run.motion(f"{modality}/{name}/{i}/repeat{r}", make))
                    repeats.append(evaluator.motion_features(again))
                multimodal[name] = np.stack(repeats)
        table = {}
        robot = robots.get(modality, robots.get(""))
        for name, motions in rows.items():
            successes = None
            if robot is not None:
                successes = []
                for i, (motion, case) in enumerate(zip(motions, cases)):
                    successes.append(run.json(f"{modality}/{name}/{i}/success",
                                              lambda: tracked_success(success_criterion(tokenizer, case), case, motion, robot)))  # noqa: B023
            table[name] = score(tokenizer, cases, motions, gt_features, evaluator, replications, seed, successes)
            if name in multimodal:
                mm = metrics.replicate(lambda s: metrics.multimodality(multimodal[name], n_pairs=10, seed=s), replications, seed)  # noqa: B023
                table[name]["multimodality"] = [float(mm.mean), float(mm.interval)]
        result["tables"][modality] = table
        progress(f"{modality}: scored {len(rows)} rows on {len(cases)} test clips")
    for set_name, (modality, entries) in sets.items():
        from uniact_core.evaluation.held_out import evaluate_held_out

        result.setdefault("held_out", {})[set_name] = evaluate_held_out(set_name, entries, modality, dataset, generators, evaluator,
                                                                        run, seed, replications, seconds, progress, held_out_template,
                                                                        guidance, search, search_horizon)  # fmt: skip
    if run.resumed:
        progress(f"resumed {run.resumed} finished pieces of an interrupted run")
    run.finish()
    return result


#: the columns of the main table; every other value of a row is a task score (its own table)
TABLE1_KEYS = ("fid", "diversity", "mm_dist", "r1", "r2", "r3", "multimodality", "root_error_m", "genre", "success_pct")


def _cell(row: dict[str, Any], key: str, digits: int = 3) -> str:
    return metrics.format_value(row.get(key), digits)


def markdown(result: dict[str, Any]) -> str:
    lines = ["| modality | method | FID ↓ | Diversity → | MM-Dist ↓ | R@1 ↑ | R@2 ↑ | R@3 ↑ | MModality ↑ | root error (m) ↓ | Genre ↑ | success % ↑ |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for modality, table in result["tables"].items():
        for name, row in table.items():
            cells = [modality, name] + [_cell(row, k, 1 if k == "success_pct" else 3) for k in TABLE1_KEYS]
            lines.append("| " + " | ".join(cells) + " |")
    for modality, table in result["tables"].items():  # per-clip task scores: mean ± 95 % bootstrap interval
        keys = sorted({k for row in table.values() for k in row if k not in TABLE1_KEYS})
        if not keys:
            continue
        lines += ["", f"Task scores, {modality} (mean over the test clips ± 95 % bootstrap interval):", "",
                  "| method | " + " | ".join(keys) + " |", "|---|" + "---:|" * len(keys)]  # fmt: skip
        lines += [f"| {name} | " + " | ".join(_cell(row, k) for k in keys) + " |" for name, row in table.items()]
    for name, held in result.get("held_out", {}).items():
        from uniact_core.evaluation.held_out import markdown as held_out_markdown

        lines += ["", held_out_markdown(name, held)]
    return "\n".join(lines)


def write_outputs(result: dict[str, Any], json_out: Path | None, md_out: Path | None) -> None:
    from uniact_core.atomic import write_text_atomic

    if json_out:
        write_text_atomic(json_out, json.dumps(result, indent=2))
    if md_out:
        write_text_atomic(md_out, markdown(result) + "\n")
