"""Tracker benchmark and the paper's Table 2 analog ("Motion tracking evaluation with discrete
motion representation"): trackers fed raw references vs. references routed through the motion
tokenizer first (``tok.decode(tok.encode(clip))``, the "+FSQ" route).

Settings, each run with every tracker and both routes:

* ``low_quality`` — test clips of each category (text, music, trajectory) corrupted by the paper's
  noise model (``NoiseModel(scale=s)``, supplement "Robustness analysis"), for every scale of the
  sweep; scale 0 is the clean reference (reported in the sweep, not in Table 2 (a)).
* ``unseen`` — motion the tokenizer never saw, cut into ``seconds``-long pieces: the held-out
  sources of a dataset given as ``unseen_dir`` (the real corpus: ``lafan-test2`` and the OMOMO
  evaluation clip), or every MotionClip ``.npz`` under it; plus holosoma's 131.5 s dance unless
  left out (tokenizer v2 trains on it, so ``make results`` leaves it out).
* ``reconstruction`` — clean training clips of each category.

All metrics are measured against the **clean** reference (the noisy or decoded clip is only what
the tracker is fed), at the 50 Hz control rate, over the frames tracked before a fall:

* MPJPE (cm): FK of all 30 bodies, root-relative, each in its own pelvis frame
  (:func:`uniact_core.sim.metrics.metrics`, BeyondMimic's convention);
* joint velocity error (rad/s): mean |q̇ − q̇_ref| over joints and frames;
* body velocity error (cm/s): mean ‖v − v_ref‖ of the root-relative body positions above (the
  unit of the paper's "Error vel.");
* success: the motion was *performed*: no fall and MPJPE against the clean reference below
  :data:`uniact_core.sim.metrics.PERFORMED_MPJPE_CM` (8 cm); "no fall" is reported beside it.

Every (clip, noise scale) gets its own seeded noise, shared by both routes and all trackers, so
results are paired and do not depend on the number of workers.

    result = tracking_table("data/ua-net-mini-demo", ["pd", "beyondmimic"], fsq=True)
    print(markdown(result))
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sys
import zlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import typer

from uniact_core.dataset.format import FPS as DATASET_FPS
from uniact_core.motion import MotionClip
from uniact_core.options import name_values
from uniact_core.provenance import provenance
from uniact_core.resume import ResumableRun

SETTINGS = ("low_quality", "unseen", "reconstruction")
SETTING_TITLES = {
    "low_quality": "Low-quality reference motions",
    "unseen": "Unseen motions",
    "reconstruction": "Reconstruction",
}
REF_FPS = DATASET_FPS  # dataset and tokenizer rate; noise bursts are counted in these frames
METRICS = ("mpjpe_cm", "joint_vel_err_rad_s", "body_vel_err_cm_s")


def categories_of_plugins() -> tuple[str, ...]:
    """The reference categories: the clip kinds the installed modalities declare as their
    evaluation categories (``ModalityTokenizer.evaluation_category``), text first."""
    from uniact_core.plugins import get_registry

    return get_registry().categories()


def __getattr__(name: str):
    if name == "CATEGORIES":  # the categories of the installed plugins, read when asked for
        return categories_of_plugins()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@dataclass
class Reference:
    """One clean reference: what a run is measured against."""

    setting: str  # "low_quality" | "unseen" | "reconstruction"
    category: str  # text / music / trajectory, or the unseen source ("holosoma-dance", "imported")
    clip_id: str
    clean: MotionClip  # 30 fps, cropped


# -- references ----------------------------------------------------------------------------------


def _seq(seed: int, *parts: Any) -> np.random.SeedSequence:
    return np.random.SeedSequence([seed, *(zlib.crc32(str(p).encode()) for p in parts)])


def crop(clip: MotionClip, seconds: float, start_s: float = 0.0, keep_root: bool = False) -> MotionClip:
    """``seconds`` of ``clip`` from ``start_s`` at the reference rate. The tables feed joints only
    (as a streamed generator does); ``keep_root`` keeps the root for judging a lean or a path."""
    clip = clip.resample(REF_FPS)
    a = round(start_s * REF_FPS)
    b = a + max(2, round(seconds * REF_FPS))
    root = keep_root and clip.root_pos is not None and clip.root_quat is not None
    return MotionClip(clip.dof_pos[a:b], REF_FPS, root_pos=clip.root_pos[a:b] if root else None,
                      root_quat=clip.root_quat[a:b] if root else None, meta=dict(clip.meta))  # fmt: skip


def pieces(clip: MotionClip, seconds: float, keep_root: bool = False) -> list[MotionClip]:
    """``seconds``-long pieces (a clip shorter than that is one piece; a remainder is dropped)."""
    count = max(1, int(clip.duration // seconds))
    return [crop(clip, seconds, i * seconds, keep_root) for i in range(count)]


def select_clips(dataset, modality: str, split: str, n: int, seed: int = 0) -> list:
    """``n`` seeded clips of one modality and split, one per group (base motion) first."""
    records = sorted(dataset.select(modality, split), key=lambda r: r.id)
    order = np.random.default_rng(_seq(seed, "select", modality, split)).permutation(len(records))
    picked, rest, groups = [], [], set()
    for i in order:
        record = records[i]
        (rest if record.group in groups else picked).append(record)
        groups.add(record.group)
    return (picked + rest)[:n]


def dataset_references(
    data: str | os.PathLike, setting: str, split: str, clips: int, seconds: float, seed: int = 0,
    categories: Sequence[str] | None = None,
) -> list[Reference]:
    """``clips`` references of each category (default: the plugins' evaluation categories)."""
    from uniact_core.dataset.format import Dataset

    dataset = Dataset(data)
    refs = []
    for category in categories_of_plugins() if categories is None else categories:
        for record in select_clips(dataset, category, split, clips, seed):
            refs.append(Reference(setting, category, record.id, crop(dataset.motion(record), seconds)))
    return refs


def source_group(source: str) -> str:
    """A source's family for the tables: ``twist2-walk-004`` → ``twist2-walk`` (numbered takes of
    one kind of motion are one row)."""
    return re.sub(r"-\d+$", "", source)


def unseen_references(
    seconds: float, unseen_dir: str | os.PathLike | None = None, dance: bool = True, limit: int | None = None,
    keep_root: bool = False,
) -> list[Reference]:
    """The holosoma dance cut into pieces (needs the holosoma wheel) + imported clips (with their
    root when ``keep_root`` and they have one)."""
    refs: list[Reference] = []
    if dance:
        from uniact_core.sim.references import holosoma_dance_clip

        dance_pieces = pieces(holosoma_dance_clip(), seconds)[:limit]
        refs += [Reference("unseen", "holosoma-dance", f"dance-{i:02d}", p) for i, p in enumerate(dance_pieces)]
    if unseen_dir is not None and (Path(unseen_dir) / "index.json").is_file():
        # A UniAct dataset (e.g. the real corpus): its held-out clips, i.e. whole sources no model trained on.
        from uniact_core.dataset.format import Dataset

        dataset = Dataset(unseen_dir)
        held_out = []
        for record in dataset.select(split="test") + dataset.select(split="eval"):
            for i, piece in enumerate(pieces(dataset.motion(record), seconds, keep_root)):
                held_out.append(Reference("unseen", source_group(record.labels.get("source", "held-out")),
                                          f"{record.id}-{i:02d}", piece))  # fmt: skip
        if not held_out:
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"{unseen_dir}: the dataset has no held-out (test or eval) clips")
        refs += held_out[:limit]
    elif unseen_dir is not None:
        files = sorted(Path(unseen_dir).rglob("*.npz"))
        if not files:
            from uniact_core.errors import UniactInputError

            raise UniactInputError(f"{unseen_dir}: no MotionClip .npz files")
        imported = []
        for file in files:
            for i, piece in enumerate(pieces(MotionClip.load(file), seconds, keep_root)):
                imported.append(Reference("unseen", "imported", f"{file.stem}-{i:02d}", piece))
        refs += imported[:limit]
    return refs


def corrupt(clip: MotionClip, scale: float, seed: int, key: str) -> MotionClip:
    """The paper's noise at ``scale`` (0: the clip itself), seeded by (seed, clip, scale)."""
    if scale == 0:
        return clip
    from uniact_core.dataset.noise import NoiseModel

    rng = np.random.default_rng(_seq(seed, "noise", key, f"{float(scale):g}"))
    return NoiseModel(scale=float(scale)).apply(clip, rng)


def through_fsq(tokenizer, clip: MotionClip) -> MotionClip:
    """``tok.decode(tok.encode(clip))``, cut back to the clip's length (encoding pads to whole tokens)."""
    decoded = tokenizer.decode(tokenizer.encode(clip)).resample(REF_FPS)
    n = min(clip.num_frames, decoded.num_frames)
    return MotionClip(decoded.dof_pos[:n], REF_FPS, meta={"source": "fsq"})


# -- one run ---------------------------------------------------------------------------------------

_TRACKERS: dict[str, Any] = {}


def _tracker(name: str, options: dict | None, judge: dict | None = None):
    """The judged tracker, one per (name, options, judge settings) and process. ``judge``:
    ``{"physics_hz": Hz, "isolate": bool}``. ``NAME@LABEL`` is tracker ``NAME`` shown as its own
    row (e.g. ``beyondmimic@v3`` with another ``policy`` option)."""
    judge = judge or {}
    key = json.dumps([name, options or {}, judge], sort_keys=True)
    if key not in _TRACKERS:
        from uniact_core.plugins import get_registry
        from uniact_core.sim.g1 import PHYSICS_HZ, SimConfig

        config = SimConfig(physics_hz=float(judge.get("physics_hz", PHYSICS_HZ)))
        registered = name.partition("@")[0]
        _TRACKERS[key] = get_registry().tracker(registered, config, isolate=bool(judge.get("isolate")), **(options or {}))
    return _TRACKERS[key]


def _performed_limit() -> float:
    from uniact_core.sim.metrics import PERFORMED_MPJPE_CM  # lazy: MuJoCo stays out of CLI start-up

    return PERFORMED_MPJPE_CM


def _worker_init() -> None:
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = "1"


def measure(result, clean: MotionClip, category: str) -> dict[str, Any]:
    """Metrics of one tracked run against the clean reference (both at the control rate)."""
    from uniact_core.sim.metrics import metrics, performed
    from uniact_core.tracker import TrackResult

    n = min(len(result.dof_pos), clean.num_frames)
    result = TrackResult(result.dof_pos[:n], result.root_pos[:n], result.root_quat[:n], result.joint_error[:n],
                         result.fell, result.fall_step, result.info)  # fmt: skip
    m = metrics(result, MotionClip(clean.dof_pos[:n], clean.fps))
    mpjpe_cm = float(m["mpjpe_cm"])
    return {
        "frames": int(n),
        "tracked_s": float(n / clean.fps),
        "reference_s": float(clean.num_frames / clean.fps),
        "tampered": False,
        "fell": bool(result.fell),
        "no_fall": not result.fell,
        "fall_time_s": float((result.fall_step + 1) / clean.fps) if result.fell else -1.0,
        "success": performed(result.fell, mpjpe_cm),
        "mpjpe_cm": mpjpe_cm,
        "joint_vel_err_rad_s": float(m["joint_vel_error"].mean()),
        "body_vel_err_cm_s": m["body_vel_error_cm_s"],
        "joint_error_rad": float(m["joint_error"].mean()),
    }


def tampered_run(message: str) -> dict[str, Any]:
    """The verdict on a run whose tracker changed the judge's simulation: void, never a success."""
    return {"frames": 0, "tracked_s": 0.0, "reference_s": None, "tampered": True, "tamper": message, "fell": True, "no_fall": False,
            "fall_time_s": 0.0, "success": False, "mpjpe_cm": None, "joint_vel_err_rad_s": None,
            "body_vel_err_cm_s": None, "joint_error_rad": None}  # fmt: skip


def _run_task(task: tuple) -> dict[str, Any]:
    from uniact_core.errors import TamperError

    name, options, (fed, fed_fps), (clean, clean_fps), category, seed, root, judge = task
    tracker = _tracker(name, options, judge)
    hz = tracker.control_hz
    fed_clip = MotionClip(fed, fed_fps, *(root or (None, None))).resample(hz)
    clean_clip = MotionClip(clean, clean_fps).resample(hz)
    try:
        result = tracker.run(fed_clip, seed=seed)
    except TamperError as exc:
        return tampered_run(str(exc))
    return measure(result, clean_clip, category)


# -- the benchmark -------------------------------------------------------------------------------


def _mean(values: Iterable[float]) -> float | None:
    values = list(values)
    return float(np.mean(values)) if values else None


def summarize(runs: list[dict]) -> dict[str, Any]:
    n = len(runs)
    honest = [r for r in runs if not r.get("tampered")]
    return {
        "n": n,
        "success_rate": 100.0 * sum(r["success"] for r in runs) / n if n else None,
        "no_fall_rate": 100.0 * sum(not r["fell"] for r in runs) / n if n else None,
        "falls": sum(r["fell"] for r in runs),
        "tampered": n - len(honest),
        "tracked_s": _mean(r.get("tracked_s", 0.0) for r in runs),
        "tracked_pct": _mean(100.0 * r["tracked_s"] / r["reference_s"] for r in runs if r.get("reference_s")),
        **{k: _mean(r[k] for r in honest) for k in METRICS},
    }


def _group(runs: list[dict], keys: Sequence[str]) -> list[dict]:
    cells: dict[tuple, list[dict]] = {}
    for r in runs:
        cells.setdefault(tuple(r[k] for k in keys), []).append(r)
    return [{**dict(zip(keys, key)), **summarize(group)} for key, group in cells.items()]


def tracking_table(
    data: str | os.PathLike,
    trackers: Sequence[str],
    *,
    noise_scales: Sequence[float] = (0, 1, 2, 4, 8),
    fsq: bool = True,
    tokenizer=None,
    variants: dict[str, str | os.PathLike] | None = None,
    split: str = "test",
    train_split: str = "train",
    clips: int = 20,
    seconds: float = 10.0,
    unseen_dir: str | os.PathLike | None = None,
    unseen_dance: bool = True,
    unseen_clips: int | None = None,
    settings: Sequence[str] = SETTINGS,
    categories: Sequence[str] | None = None,
    workers: int = 2,
    seed: int = 0,
    tracker_options: dict[str, dict] | None = None,
    progress: bool | Callable[[int, int], None] = False,
    resume: bool = True,
    feed_root: bool = False,
    whole_dance: bool = False,
    physics_hz: float = 200.0,
    isolate: bool = False,
) -> dict[str, Any]:
    """Run every tracker on every reference of the chosen settings, raw and (with ``fsq``)
    through the motion tokenizer; returns ``{"config", "units", "table", "by_scale", "sweep",
    "runs"}`` (JSON-serialisable; render with :func:`markdown`).

    ``tokenizer``: a motion tokenizer, a checkpoint folder, or None for the registered motion
    target's default checkpoint (:meth:`~uniact_core.plugins.Registry.target`).
    ``categories``: the dataset clip kinds of the references (default: the plugins' evaluation categories).
    ``variants``: more motion tokenizers (name → checkpoint folder, e.g. the Table 2 ablations), each
    one more route ``fsq:NAME``, shown as ``TRACKER + FSQ (NAME)``.
    ``progress``: True for a rich progress bar, or a callback ``(done, total)``.
    ``resume``: keep every finished run (:class:`~uniact_core.resume.ResumableRun`), so the same
    call after an interruption only runs the rest.
    ``feed_root``: references that have a root (the real corpus, UA-Net-mini walks) are fed with it
    (a general tracker reads its velocity, height and lean); otherwise joints only, as a generator
    streams them. ``whole_dance``: the 131.5 s holosoma dance once more, uncut, without its root.
    ``physics_hz`` and ``isolate``: the judge's physics rate and whether each controller runs in a
    process of its own (:mod:`uniact_core.sim.isolation`). A run whose tracker changes the judge's
    simulation gets the verdict ``tampered`` (never a success).
    """
    from uniact_core.errors import UniactInputError

    unknown = set(settings) - set(SETTINGS)
    if unknown:
        raise UniactInputError(f"unknown settings {sorted(unknown)}; choose from {', '.join(SETTINGS)}")
    categories = categories_of_plugins() if categories is None else tuple(categories)
    trackers = list(trackers)
    if not trackers:
        raise UniactInputError("no trackers given")
    tracker_options = tracker_options or {}
    judge = {"physics_hz": float(physics_hz), "isolate": bool(isolate)}
    for name in trackers:  # fail fast (unknown name, missing policy or wheel) before any work
        _tracker(name, tracker_options.get(name), judge)
    tok = None
    tokenizers: dict[str, Any] = {}  # route → tokenizer
    if fsq:
        from uniact_core.plugins import get_registry
        from uniact_core.tokenizer import ModalityTokenizer

        # the motion target's tokenizer from the registry (the core imports no plugin)
        default = get_registry().target()
        if isinstance(tokenizer, ModalityTokenizer):
            tok = tokenizer
        else:
            tok = default if tokenizer is None else default.at(tokenizer)
        tokenizers["fsq"] = tok
        tokenizers.update({f"fsq:{name}": default.at(path) for name, path in (variants or {}).items()})
    elif variants:
        raise UniactInputError("tokenizer variants need the FSQ route (fsq=True / --fsq)")
    for route_tok in tokenizers.values():
        route_tok.loaded  # noqa: B018  (raises MissingCheckpointError with the training command)
    routes = ["raw", *tokenizers]

    # (reference, noise scale) pairs, then what each route feeds the trackers
    refs: list[tuple[Reference, float]] = []
    if "low_quality" in settings:
        for ref in dataset_references(data, "low_quality", split, clips, seconds, seed, categories):
            refs += [(ref, float(s)) for s in noise_scales]
    if "unseen" in settings:
        refs += [(r, 0.0) for r in unseen_references(seconds, unseen_dir, unseen_dance, unseen_clips, feed_root)]
        if whole_dance:
            from uniact_core.sim.references import holosoma_dance_clip

            # at its own 50 fps: a 30 fps round trip blurs its fastest moves (TWIST2 fell at 29.5 s on
            # the round trip and stayed up on the original)
            refs.append((Reference("unseen", "holosoma-dance-whole", "dance-whole", holosoma_dance_clip()), 0.0))
    if "reconstruction" in settings:
        train = dataset_references(data, "reconstruction", train_split, clips, seconds, seed, categories)
        refs += [(r, 0.0) for r in train]

    tasks, meta = [], []
    for ref, scale in refs:
        noisy = corrupt(ref.clean, scale, seed, ref.clip_id)
        fed = {"raw": noisy} | {route: through_fsq(t, noisy) for route, t in tokenizers.items()}
        run_seed = int(_seq(seed, "run", ref.clip_id).generate_state(1)[0] % (2**31))
        root = None
        if feed_root and ref.clean.root_pos is not None and ref.clean.root_quat is not None:
            root = (ref.clean.root_pos, ref.clean.root_quat)  # the tokenizer carries joints only: every route keeps it
        for name in trackers:
            for route in routes:
                options = tracker_options.get(name)
                clip = fed[route]
                tasks.append((name, options, (clip.dof_pos, clip.fps), (ref.clean.dof_pos, ref.clean.fps), ref.category,
                              run_seed, root if clip.fps == ref.clean.fps else None, judge))  # fmt: skip
                meta.append({"tracker": name, "route": route, "setting": ref.setting, "category": ref.category,
                             "noise_scale": scale, "clip": ref.clip_id})  # fmt: skip

    config = {
        "data": str(data), "trackers": trackers, "noise_scales": [float(s) for s in noise_scales], "fsq": fsq,
        "tokenizer": str(tok.checkpoint) if tok is not None else None,
        "codebook_size": tok.codebook_size if tok is not None else None,
        "downsample": tok.downsample if tok is not None else None,
        "routes": routes,
        "variants": {route.partition(":")[2]: {"tokenizer": str(t.checkpoint), "codebook_size": t.codebook_size,
                                               "downsample": t.downsample}
                     for route, t in tokenizers.items() if route != "fsq"},
        "split": split, "train_split": train_split, "clips": clips, "seconds": seconds,
        "unseen_dir": str(unseen_dir) if unseen_dir else None, "unseen_dance": unseen_dance,
        "unseen_clips": unseen_clips, "settings": list(settings), "categories": list(categories), "seed": seed,
        "performed_mpjpe_cm": _performed_limit(), "feed_root": feed_root, "whole_dance": whole_dance,
        "physics_hz": float(physics_hz), "isolate": bool(isolate),
    }  # fmt: skip
    inputs = hashlib.sha256()  # the references themselves: a re-made dataset never reuses old runs
    for name, options, (fed_dof, _), (clean_dof, _), category, run_seed, root, _ in tasks:
        inputs.update(json.dumps([name, options, category, run_seed], sort_keys=True).encode())
        inputs.update(np.ascontiguousarray(fed_dof).tobytes() + np.ascontiguousarray(clean_dof).tobytes())
        for array in root or ():
            inputs.update(np.ascontiguousarray(array).tobytes())
    identity = {**config, "inputs": inputs.hexdigest(), "tracker_options": tracker_options,
                "tracker_weights": {t: _tracker(t, tracker_options.get(t), judge).weights() for t in trackers}}  # fmt: skip
    run = ResumableRun("eval-tracking", identity, keep=resume)
    runs = [dict(m, **r) for m, r in zip(meta, _execute(tasks, workers, progress, run))]
    run.finish()
    lq = [r for r in runs if r["setting"] == "low_quality"]
    table = []
    for name in trackers:
        for route in routes:
            row: dict[str, Any] = {"tracker": name, "route": route, "method": method_name(name, route)}
            for setting in settings:
                mine = [r for r in runs if r["tracker"] == name and r["route"] == route and r["setting"] == setting]
                if setting == "low_quality":
                    mine = [r for r in mine if r["noise_scale"] > 0]
                row[setting] = summarize(mine)
            table.append(row)
    return {
        "config": config,
        "made": provenance(),
        "units": {"mpjpe_cm": "cm", "joint_vel_err_rad_s": "rad/s", "body_vel_err_cm_s": "cm/s", "success_rate": "%"},
        "table": table,
        "by_scale": _group(lq, ("tracker", "route", "noise_scale")),
        "sweep": _group(lq, ("tracker", "route", "category", "noise_scale")),
        "by_source": _group([r for r in runs if r["setting"] == "unseen"], ("tracker", "route", "category")),
        "runs": runs,
    }


def _is_terminal() -> bool:
    from rich.console import Console

    return Console().is_terminal


def _execute(tasks: list[tuple], workers: int, progress, run: ResumableRun) -> list[dict]:
    total = len(tasks)
    bar = None
    if progress is True and not _is_terminal():
        step = max(1, total // 20)  # a log file: one line per 5 %

        def tick(done: int) -> None:
            if done % step == 0 or done == total:
                print(f"tracking {done}/{total}", file=sys.stderr, flush=True)

    elif progress is True:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        bar = Progress(
            TextColumn("tracking"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn()
        )
        bar.start()
        job = bar.add_task("tracking", total=total)
        tick = lambda done: bar.update(job, completed=done)
    elif callable(progress):
        tick = lambda done: progress(done, total)
    else:
        tick = lambda done: None
    stored = {i: run.stored_json(str(i)) for i in range(total)}  # finished by an interrupted identical run
    results: dict[int, dict] = {i: r for i, r in stored.items() if r is not None}
    pending = [i for i in range(total) if i not in results]

    def done(i: int, result: dict) -> None:
        results[i] = result
        run.put_json(str(i), result)
        tick(len(results))

    try:
        tick(len(results))
        if workers <= 1 or len(pending) <= 1:
            for i in pending:
                done(i, _run_task(tasks[i]))
        else:
            import multiprocessing as mp

            # spawn: the parent may hold torch / OpenMP threads (tokenizer), which fork does not survive
            with mp.get_context("spawn").Pool(min(workers, len(pending)), initializer=_worker_init) as pool:
                for i, r in zip(pending, pool.imap(_run_task, [tasks[i] for i in pending], chunksize=1)):
                    done(i, r)
    finally:
        if bar is not None:
            bar.stop()
    return [results[i] for i in range(total)]


# -- markdown ------------------------------------------------------------------------------------


def _f(value, digits: int = 2) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def _cells(s: dict) -> list[str]:
    if not s or not s.get("n"):
        return ["–"] * 5
    return [_f(s["mpjpe_cm"]), _f(s["joint_vel_err_rad_s"]), _f(s["body_vel_err_cm_s"], 1), _f(s["success_rate"], 1),
            _f(s.get("no_fall_rate"), 1)]  # fmt: skip


def method_name(tracker: str, route: str) -> str:
    """``raw`` → the tracker; ``fsq`` → ``TRACKER + FSQ``; ``fsq:NAME`` → ``TRACKER + FSQ (NAME)``."""
    if route == "raw":
        return tracker
    variant = route.partition(":")[2]
    return f"{tracker} + FSQ" + (f" ({variant})" if variant else "")


def _name(row: dict) -> str:
    return method_name(row["tracker"], row["route"])


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(row) + " |" for row in rows] + [""]


METRIC_HEADER = ["MPJPE cm ↓", "vel. rad/s ↓", "vel. cm/s ↓", "Suc. % ↑", "no fall % ↑"]


def markdown(result: dict[str, Any]) -> str:
    """The Table 2 analog, the noise-scale breakdown and the per-category sweep as markdown."""
    cfg = result["config"]
    settings = [s for s in SETTINGS if s in cfg["settings"]]
    if cfg["fsq"]:
        tok = f"tokenizer `{cfg['tokenizer']}` ({cfg['codebook_size']} codes, {cfg['downsample']}× downsampled)"
        for name, v in cfg.get("variants", {}).items():
            tok += f"; {name}: `{v['tokenizer']}` ({v['codebook_size']} codes, {v['downsample']}× downsampled)"
    else:
        tok = "no tokenizer (raw references only)"
    out = ["## Motion tracking with discrete motion representation (Table 2 analog)", ""]
    out += [
        (f"Data `{cfg['data']}`, {cfg['clips']} clips per category, {cfg['seconds']:g} s each, seed {cfg['seed']}; "
        f"{tok}. MPJPE (cm; FK of 30 bodies, root-relative, each in its pelvis frame), joint velocity error "
        "(rad/s), body velocity error (cm/s; the same root-relative bodies), all against the clean reference "
        "over the frames before a fall; success = the motion was performed: no fall **and** MPJPE against "
        f"the clean reference < {cfg.get('performed_mpjpe_cm', _performed_limit()):g} cm; no fall alone beside it."),
        "",
    ]  # fmt: skip
    scales = [s for s in cfg["noise_scales"] if s > 0]
    sources = (("holosoma dance pieces", cfg["unseen_dance"]), (f"held-out clips of `{cfg['unseen_dir']}`", cfg["unseen_dir"]))
    unseen = [name for name, used in sources if used]
    notes = {
        "low_quality": f"{cfg['split']} clips + noise ×" + ", ×".join(f"{s:g}" for s in scales) if scales else "none",
        "unseen": " + ".join(unseen) or "none",
        "reconstruction": f"{cfg['train_split']} clips, clean",
    }
    letters = dict(zip(settings, "abc"))
    for s in settings:
        n = max((row[s]["n"] for row in result["table"]), default=0)
        out.append(f"- ({letters[s]}) {SETTING_TITLES[s]}: {notes[s]}; {n} runs per row")
    out.append("")
    header = ["Method"] + [f"({letters[s]}) {m}" for s in settings for m in METRIC_HEADER]
    out += _table(header, [[row["method"], *(cell for s in settings for cell in _cells(row[s]))] for row in result["table"]])
    judge = f"Judge: physics {cfg.get('physics_hz', 200.0):g} Hz" + (", every controller in a process of its own" if cfg.get("isolate") else "")
    judge += "; references with a root are fed with it." if cfg.get("feed_root") else "; references fed as joints only."
    out += [judge, ""]
    void = [(row["method"], s, row[s]["tampered"], row[s]["n"]) for row in result["table"] for s in settings if row[s].get("tampered")]
    if void:
        out += ["**tampered** (the tracker changed the judge's simulation; void, never a success): "
                + "; ".join(f"{m}: {t} of {n} runs in ({letters[s]})" for m, s, t, n in void), ""]  # fmt: skip
    if result.get("by_source"):
        out += ["### Unseen motion by source", ""]
        rank = {t: i for i, t in enumerate(cfg["trackers"])}
        route = {r: i for i, r in enumerate(cfg["routes"])}
        rows = sorted(result["by_source"], key=lambda r: (r["category"], rank[r["tracker"]], route[r["route"]]))
        out += _table(
            ["Source", "Method", "n", "no fall % ↑", "performed % ↑", "tracked s ↑", "tracked % of the clip ↑", "MPJPE cm ↓", "tampered"],
            [[s["category"], _name(s), str(s["n"]), _f(s["no_fall_rate"], 1), _f(s["success_rate"], 1),
              _f(s["tracked_s"], 1), _f(s.get("tracked_pct"), 1), _f(s["mpjpe_cm"]), str(s["tampered"])] for s in rows],
        )  # fmt: skip
    if result["by_scale"]:
        out += ["### By noise scale (all categories)", ""]
        rank = {t: i for i, t in enumerate(cfg["trackers"])}
        route = {r: i for i, r in enumerate(cfg["routes"])}
        rows = sorted(result["by_scale"], key=lambda r: (rank[r["tracker"]], route[r["route"]], r["noise_scale"]))
        out += _table(
            ["Method", "noise", "n", *METRIC_HEADER, "falls"],
            [[_name(s), f"×{s['noise_scale']:g}", str(s["n"]), *_cells(s), str(s["falls"])] for s in rows],
        )
        out += ["### Sweep: tracker × category × noise × route", ""]
        order = {c: i for i, c in enumerate(categories_of_plugins())}
        rows = sorted(
            result["sweep"],
            key=lambda r: (rank[r["tracker"]], order.get(r["category"], 9), r["noise_scale"], route[r["route"]]),
        )
        out += _table(
            ["Tracker", "route", "category", "noise", "n", *METRIC_HEADER, "falls"],
            [[s["tracker"], s["route"], s["category"], f"×{s['noise_scale']:g}", str(s["n"]), *_cells(s),
              str(s["falls"])] for s in rows],
        )  # fmt: skip
    return "\n".join(out)


# -- CLI -----------------------------------------------------------------------------------------


def _floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x.strip()]


def bench_trackers_command(
    data: Path = typer.Option(..., "--data", help="UniAct dataset folder (e.g. data/ua-net-mini-demo)."),
    split: str = typer.Option("test", "--split", help="Split of the low-quality (noise sweep) references."),
    trackers: str = typer.Option("", "--trackers", help="Comma-separated tracker names (default: every tracker registered for the benchmark, role 'bench')."),
    noise_scale: str = typer.Option("0,1,2,4,8", "--noise-scale", help="Noise-model scales; 0 = clean."),
    fsq: bool = typer.Option(False, "--fsq", help="Also route every reference through the motion tokenizer."),
    tokenizer: Path | None = typer.Option(
        None, "--tokenizer", help="Motion tokenizer checkpoint (default: models/tokenizers/motion)."
    ),
    variant: list[str] = typer.Option(
        [], "--variant", help="NAME=DIR: one more FSQ route through this tokenizer (repeatable; the ablations)."
    ),
    clips: int = typer.Option(20, "--clips", help="Clips per category (and per setting)."),
    seconds: float = typer.Option(10.0, "--seconds", help="Clip length (s); unseen motion is cut to pieces this long."),
    unseen: Path | None = typer.Option(None, "--unseen",
        help="Unseen set: a dataset's held-out clips (e.g. data/real-g1) or a folder of MotionClip .npz files."),
    no_dance: bool = typer.Option(False, "--no-dance", help="Leave holosoma's dance out of the unseen set."),
    unseen_clips: int | None = typer.Option(
        None, "--unseen-clips", help="At most this many pieces per unseen source (default all)."
    ),
    settings: str = typer.Option(",".join(SETTINGS), "--settings", help="Any of low_quality,unseen,reconstruction."),
    workers: int = typer.Option(2, "--workers", help="Tracking processes."),
    seed: int = typer.Option(0, "--seed"),
    json_out: Path | None = typer.Option(None, "--json-out", help="Write the full result (every run) as JSON."),
    md_out: Path | None = typer.Option(None, "--md-out", help="Write the markdown tables."),
    resume: bool = typer.Option(True, "--resume/--no-resume", help="Reuse the finished runs of an interrupted identical command."),
    feed_root: bool = typer.Option(False, "--feed-root", help="Feed references that have a root with it (default: joints only, as generated motion streams)."),
    whole_dance: bool = typer.Option(False, "--whole-dance", help="Add the whole 131.5 s holosoma dance, uncut and without its root, to the unseen set."),
    physics_hz: float = typer.Option(200.0, "--physics-hz", min=50.0, max=2000.0, help="The judge's physics rate (200: the paper's)."),
    isolate: bool = typer.Option(False, "--isolate", help="Run every controller in a process of its own that sees copies only."),
    plot: Path | None = typer.Option(None, "--plot", help="Write a figure (.png): seconds tracked and performed % per tracker and unseen source."),
    policy: list[str] = typer.Option([], "--policy", help="TRACKER=FILE.onnx: that tracker's policy (repeatable); name a row NAME@LABEL in --trackers to compare policies of one tracker."),
) -> None:
    """Trackers on clean / noisy / FSQ-routed references; the paper's Table 2 analog."""
    from uniact_core.atomic import write_text_atomic
    from uniact_core.plugins import get_registry

    names = [t.strip() for t in trackers.split(",") if t.strip()] or get_registry().trackers_with("bench")
    policies = name_values(policy, "--policy")
    stray = sorted(set(policies) - set(names))
    if stray:
        from uniact_core.errors import UniactInputError

        raise UniactInputError(f"--policy names {', '.join(stray)}, not among the trackers ({', '.join(names)})")
    result = tracking_table(
        data, names, noise_scales=_floats(noise_scale), fsq=fsq,
        tokenizer=tokenizer, variants=name_values(variant, "--variant"), split=split, clips=clips, seconds=seconds, unseen_dir=unseen, unseen_dance=not no_dance,
        unseen_clips=unseen_clips, settings=[s.strip() for s in settings.split(",") if s.strip()], workers=workers,
        seed=seed, progress=True, resume=resume, feed_root=feed_root, whole_dance=whole_dance, physics_hz=physics_hz,
        isolate=isolate, tracker_options={name: {"policy": path} for name, path in policies.items()},
    )  # fmt: skip
    text = markdown(result)
    if plot is not None:
        from uniact_core.evaluation.tracking_plot import plot_by_source

        plot_by_source(result, plot)
    if json_out is not None:
        json_out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(json_out, json.dumps(result, indent=1))
    if md_out is not None:
        md_out.parent.mkdir(parents=True, exist_ok=True)
        write_text_atomic(md_out, text + "\n")
    typer.echo(text)
