"""Held-out instruction sets: ``uniact eval generation --held-out NAME``.

A modality plugin ships such a set through :meth:`~uniact_core.tokenizer.ModalityTokenizer.held_out_sets`
(text: hand-written paraphrases no training path reads), each instruction labelled with the
dataset motion class it asks for (``verb``), the ``side`` it names (left / right / both / none)
and the body ``part`` that must move (arm / leg / torso). Two checks per row:

* **Class R@1 / R@3** with the evaluator: each motion's feature ranks 32 class prototypes — its
  intended class and 31 other classes drawn at random (chance 1/32) — by Euclidean distance; a
  prototype is the normalised mean feature of the dataset's single-action clips of that class.
  Replicated over draws (mean ± 95 % interval, as R-precision).
* **Kinematic side / body-part check** (no learned model): how far each limb moves from the
  default stance (95th percentile over frames; hands relative to their shoulder in the torso
  frame, feet relative to the pelvis, for the torso the farther-moving shoulder relative to the
  pelvis). The part passes when it moves visibly (:data:`VISIBLE_M`); the side when the named
  limb moves more than the other (both: the weaker within half of the stronger; a sided torso
  action: its lean / twist goes that way). Pass = part and side; a share over the set.

Rows: each generator on the set; the same generator on a template text of the same class (the
dataset's own wording for the ground-truth clip: how much of a miss is the phrasing);
ground truth (a dataset clip of the class and side, left out of its prototype); retrieval (the
training clip whose text is nearest to the instruction by the evaluator's text features); and the
default stance held still (the checks' floor).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from uniact_core.evaluation import metrics
from uniact_core.motion import MotionClip

#: how far (m) a part must move from the default stance to count as moving: a hand 8 cm, a foot
#: 2.5 cm, a shoulder 3 cm. The smallest deliberate moves of the dataset sit just above these (a
#: calf raise lifts the ankles 2.7 cm, a nod moves the shoulders 3.6 cm, a dumbbell curl the hand
#: 9.7 cm); a motion that stays in the default stance moves 0.
VISIBLE_M = {"arm": 0.08, "leg": 0.025, "torso": 0.03}
_BODIES = ("left_shoulder_pitch_link", "right_shoulder_pitch_link", "left_wrist_yaw_link", "right_wrist_yaw_link",
           "left_ankle_roll_link", "right_ankle_roll_link", "torso_link")  # fmt: skip
PROTOTYPE_CLIPS = 12  # clips per class prototype: enough for a stable mean, few enough to featurize quickly


def _kinematics():
    from uniact_core.kinematics import shared_kinematics

    return shared_kinematics(_BODIES)


def limb_activity(clip: MotionClip) -> dict[str, float]:
    """How far each limb moves from the default stance (m, 95th percentile over frames) and which
    way the torso goes (``torso_side`` > 0: to the robot's left, by lean or twist)."""
    from uniact_core.robot import g1
    from uniact_core.rotations import quat_to_mat

    q = np.vstack([g1().default_pos[None], np.asarray(clip.dof_pos, dtype=np.float64)])
    pos, quat = _kinematics().forward(q)  # pelvis upright at the origin: the pelvis frame
    torso = quat_to_mat(quat[:, 6])
    out: dict[str, float] = {}
    for k, side in enumerate(("left", "right")):
        # the hand relative to its shoulder in the torso frame: a bending waist does not move the arm
        hand = np.einsum("nji,nj->ni", torso, pos[:, 2 + k] - pos[:, k])
        out[f"arm_{side}"] = float(np.percentile(np.linalg.norm(hand[1:] - hand[0], axis=1), 95))
        out[f"leg_{side}"] = float(np.percentile(np.linalg.norm(pos[1:, 4 + k] - pos[0, 4 + k], axis=1), 95))
    middle = (pos[:, 0] + pos[:, 1]) / 2
    # the farther-moving shoulder: a bow or lean moves both, a twist turns one forward, one back
    shoulders = np.linalg.norm(pos[1:, :2] - pos[:1, :2], axis=2).max(axis=1)
    out["torso"] = float(np.percentile(shoulders, 95))
    across = pos[:, 0] - pos[:, 1]  # right shoulder → left shoulder
    twist = np.unwrap(np.arctan2(across[:, 1], across[:, 0]) - np.arctan2(across[0, 1], across[0, 0]))
    lateral = middle[:, 1] - middle[0, 1]  # +y is the robot's left
    # a lean moves the shoulders sideways, a twist turns them: both scaled to their typical size
    out["torso_side"] = float(np.mean(lateral[1:] / 0.1 + twist[1:] / 0.5))
    return out


def body_check(activity: dict[str, float], side: str, part: str) -> dict[str, bool | None]:
    """``part``: the named part moves visibly; ``side``: it is the named side that moves (None when
    the instruction names no side); ``pass``: both."""
    if part == "torso":
        moves = activity["torso"] >= VISIBLE_M["torso"]
        side_ok = None if side in ("none", "both") else (activity["torso_side"] > 0) == (side == "left")
    else:
        left, right = activity[f"{part}_left"], activity[f"{part}_right"]
        named = left if side == "left" else right if side == "right" else max(left, right)
        moves = named >= VISIBLE_M[part]
        if side in ("left", "right"):
            side_ok = named > (right if side == "left" else left)
        elif side == "both":
            side_ok = min(left, right) >= 0.5 * max(left, right)
        else:
            side_ok = None
    return {"part": bool(moves), "side": side_ok, "pass": bool(moves and side_ok is not False)}


def _clip_side(record) -> str | None:
    """The side a dataset clip was made with: its label (UA-Net-mini keeps it in
    ``labels.verb_params``), else the one side its own texts name. Without the text fallback a
    dataset that labels no sides (an import, the test suite's tiny world) would give every
    right-hand instruction the first clip of the class, often a left-hand one, as its ground truth."""
    params = record.labels.get("verb_params")
    side = record.labels.get("side") or (params.get("side") if isinstance(params, dict) else None)
    if isinstance(side, str):
        return side
    words = {w.strip(".,;:!?\"'()") for t in record.texts for w in t.lower().split()}
    named = {"left", "right"} & words
    if len(named) == 1 and "both" not in words:
        return named.pop()
    if not named and "both" in words:
        return "both"
    return None  # no side, or texts that name several: no side to match on


def class_clips(dataset, verbs: set[str]) -> dict[str, list]:
    """Single-action clips per class (test split first, then train)."""
    out: dict[str, list] = {}
    for split in ("test", "train"):
        for record in dataset.select(None, split):
            if len(record.verbs) == 1 and record.verbs[0] in verbs:
                out.setdefault(record.verbs[0], []).append(record)
    return out


def class_r_precision(features: np.ndarray, intended: list[str], prototypes: dict[str, np.ndarray],
                      own: list[np.ndarray | None], seed: int, candidates: int = 32) -> tuple[float, float]:  # fmt: skip
    """Top-1 and top-3 share of motions whose own class prototype is among the nearest of
    ``candidates`` prototypes (their class and ``candidates - 1`` others drawn with ``seed``). ``own``:
    per motion, its class prototype with the motion itself left out (ground truth), or None."""
    names = sorted(prototypes)
    rng = np.random.default_rng(seed)
    top1 = top3 = 0
    for i, verb in enumerate(intended):
        others = [n for n in names if n != verb]
        pick = [verb] + [others[j] for j in rng.permutation(len(others))[: candidates - 1]]
        protos = np.stack([own[i] if (n == verb and own[i] is not None) else prototypes[n] for n in pick])
        rank = int((np.linalg.norm(protos - features[i], axis=1) < np.linalg.norm(protos[0] - features[i])).sum())
        top1 += rank < 1
        top3 += rank < 3
    return top1 / len(intended), top3 / len(intended)


def _unit(x: np.ndarray) -> np.ndarray:
    return x / max(float(np.linalg.norm(x)), 1e-9)


def evaluate_held_out(name: str, entries: list[dict[str, Any]], modality: str, dataset, generators: dict, evaluator,
                      run, seed: int, replications: int, seconds: float, progress, template: bool = True,
                      guidance: float | None = None, search: int = 1, search_horizon: float = 0.0) -> dict[str, Any]:  # fmt: skip
    """Every row of one held-out set: class R@1/R@3 and the kinematic checks (see the module doc);
    the generators sample as the test split's rows do (``guidance``, ``search``, ``search_horizon``)."""
    from uniact_core.evaluation.generation import Case, generate_for
    from uniact_core.robot import g1

    verbs = {e["labels"]["verb"] for e in entries}
    by_class = class_clips(dataset, verbs | {v for r in dataset.select(None) if len(r.verbs) == 1 for v in r.verbs})
    missing = sorted(verbs - set(by_class))
    if missing:
        progress(f"{name}: no dataset clips of {', '.join(missing)}; those instructions are skipped")
        entries = [e for e in entries if e["labels"]["verb"] in by_class]
    # the ground-truth clip of each instruction: its class and side, the first in (test, train) order
    references = []
    for e in entries:
        clips = by_class[e["labels"]["verb"]]
        sided = [r for r in clips if _clip_side(r) == e["labels"]["side"]]
        references.append((sided or clips)[0])
    proto_records = {v: clips[:PROTOTYPE_CLIPS] for v, clips in by_class.items()}
    for e, ref in zip(entries, references):  # the reference is always part of its prototype (left out again below)
        if ref not in proto_records[e["labels"]["verb"]]:
            proto_records[e["labels"]["verb"]] = [ref] + proto_records[e["labels"]["verb"]][: PROTOTYPE_CLIPS - 1]
    flat = [r for v in sorted(proto_records) for r in proto_records[v]]
    feats = evaluator.motion_features([dataset.motion(r) for r in flat])
    index = {r.id: i for i, r in enumerate(flat)}
    sums = {v: feats[[index[r.id] for r in rs]].sum(axis=0) for v, rs in proto_records.items()}
    counts = {v: len(rs) for v, rs in proto_records.items()}
    prototypes = {v: _unit(sums[v]) for v in sums}

    def leave_out(e, ref) -> np.ndarray | None:
        v = e["labels"]["verb"]
        return _unit(sums[v] - feats[index[ref.id]]) if counts[v] > 1 else None

    texts = [e["input"] for e in entries]
    rows: dict[str, list[MotionClip]] = {}
    for model, generator in generators.items():
        def make(key: str, text: str, i: int, generator=generator) -> MotionClip:
            case = Case(None, None, text=text, raw=text)
            return run.motion(key, lambda: generate_for(generator, modality, case, dataset, seed + i, seconds, guidance=guidance,
                                                        search=search, search_horizon=search_horizon))  # fmt: skip

        rows[model] = [make(f"{name}/{model}/{i}", e["input"], i) for i, e in enumerate(entries)]
        progress(f"{name}: generated {len(entries)} clips with {model}")
        if template:  # the same class in the dataset's own (template) wording: the paraphrase's cost, same seeds
            rows[f"{model}, template wording"] = [make(f"{name}/{model}/{i}/template", (r.texts or [e["input"]])[0], i)
                                                  for i, (e, r) in enumerate(zip(entries, references))]  # fmt: skip
            progress(f"{name}: generated {len(entries)} template-worded clips with {model}")
    rows["ground truth"] = [dataset.motion(r) for r in references]
    train = [r for r in dataset.select(modality, "train") if r.texts]
    nearest = metrics.euclidean_distance_matrix(evaluator.text_features(texts), evaluator.text_features([r.texts[0] for r in train])).argmin(axis=1)
    rows["retrieval"] = [dataset.motion(train[int(j)]) for j in nearest]
    rows["still stance"] = [MotionClip(np.tile(g1().default_pos, (90, 1)), 30.0) for _ in entries]

    intended = [e["labels"]["verb"] for e in entries]
    gt_own = [leave_out(e, ref) for e, ref in zip(entries, references)]
    table: dict[str, Any] = {}
    details: list[dict[str, Any]] = [dict(e) for e in entries]
    for row, motions in rows.items():
        features = evaluator.motion_features(motions)
        own = gt_own if row == "ground truth" else [None] * len(entries)
        rep = metrics.replicate(lambda s: np.array(class_r_precision(features, intended, prototypes, own, s)), replications, seed)  # noqa: B023
        checks = [body_check(limb_activity(m), e["labels"]["side"], e["labels"]["part"]) for m, e in zip(motions, entries)]
        sided = [c["side"] for c in checks if c["side"] is not None]
        table[row] = {"r1": [float(rep.mean[0]), float(rep.interval[0])], "r3": [float(rep.mean[1]), float(rep.interval[1])],
                      "part_pct": _pct([c["part"] for c in checks], seed), "side_pct": _pct(sided, seed) if sided else None,
                      "pass_pct": _pct([c["pass"] for c in checks], seed)}  # fmt: skip
        for parts in ("arm", "leg", "torso"):
            of = [c["pass"] for c, e in zip(checks, entries) if e["labels"]["part"] == parts]
            if of:
                table[row][f"pass_pct_{parts}"] = _pct(of, seed)
        for d, c in zip(details, checks):
            d.setdefault("checks", {})[row] = c["pass"]
    progress(f"{name}: scored {len(rows)} rows on {len(entries)} instructions")
    return {"modality": modality, "instructions": len(entries), "classes": len(verbs), "rows": table, "entries": details}


def _pct(flags: list[bool], seed: int) -> list[float]:
    rep = metrics.bootstrap_mean([100.0 * bool(f) for f in flags], seed=seed)
    return [float(rep.mean), float(rep.interval)]


def markdown(name: str, held: dict[str, Any]) -> str:
    def cell(value, scale: float = 1.0, digits: int = 1) -> str:
        return "-" if value is None else f"{scale * value[0]:.{digits}f} ± {scale * value[1]:.{digits}f}"

    lines = [(f"Held-out set `{name}` ({held['modality']}): {held['instructions']} instructions, {held['classes']} classes. "
              "Class R@k over 32 class prototypes (chance 3.1 %); kinematic checks (% of instructions, ± 95 % bootstrap interval)."), "",
             "| method | class R@1 % ↑ | class R@3 % ↑ | part moves % ↑ | side right % ↑ | pass % ↑ | pass: arm | pass: leg | pass: torso |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for row, v in held["rows"].items():
        cells = [row, cell(v["r1"], 100), cell(v["r3"], 100), cell(v["part_pct"]), cell(v["side_pct"]), cell(v["pass_pct"]),
                 cell(v.get("pass_pct_arm")), cell(v.get("pass_pct_leg")), cell(v.get("pass_pct_torso"))]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
