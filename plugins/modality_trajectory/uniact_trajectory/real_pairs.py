"""Real trajectory → motion pairs from the real G1 corpus (``uniact data trajectory-pairs``).

The paper builds its trajectory data from captured walking: the root path of the capture, at
5 FPS, is the condition and the captured motion the target. The real corpus (``uniact data real``)
holds retargeted locomotion with its real root (``root_pos``/``root_quat``) as ``motion`` clips of
10 s; :func:`trajectory_samples` turns those of locomotion sources that really travel into
``trajectory`` clips, which every trajectory tokenizer reads from the root (5 FPS heading bins),
so a generator trains on them with ``--data`` and ``uniact eval generation`` scores on their test
split like on UA-Net-mini's. Splits are the corpus's (by source: ``lafan-test`` trains,
``lafan-test2`` is held out).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from uniact_core.dataset.format import Dataset, Sample, write_dataset
from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.rotations import yaw_of

#: A piece must travel this far along its root path (m) to count as walking: about 0.15 m/s over
#: 10 s; the pelvis sways ~0.3 m over 10 s of standing in place.
MIN_PATH_M = 1.5
TEXT = "walk along the path"


def is_locomotion(record) -> bool:
    """A corpus clip of a locomotion source (its recorded content says so, e.g. LAFAN1 walking)."""
    return str(record.labels.get("content", "")).startswith("locomotion")


def path_length(root_xy: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(np.asarray(root_xy, dtype=np.float64), axis=0), axis=1).sum())


def odometry_rmse(clip: MotionClip) -> float:
    """RMS distance (m) between the recorded root and the root the stance feet imply, started at the
    same pose: how far foot odometry (which scores generated walks) disagrees with the capture."""
    from uniact_core.odometry import kinematic_root

    root, _ = kinematic_root(clip.dof_pos, start_xy=clip.root_pos[0, :2], start_yaw=float(yaw_of(clip.root_quat[0])))
    return float(np.sqrt(np.mean(np.sum((root[:, :2] - clip.root_pos[:, :2]) ** 2, axis=1))))


def trajectory_samples(corpus: Dataset, sources: Sequence[str] | None = None, min_path: float = MIN_PATH_M,
                       path: str = "root") -> list[Sample]:  # fmt: skip
    """``trajectory`` samples from the corpus clips of ``sources`` (default: every locomotion
    source) whose root travels at least ``min_path`` m.

    ``path="root"`` keeps the captured root (the paper's pairs); ``"odometry"`` replaces it by the
    root the retargeted joints imply (:func:`uniact_core.odometry.walked_root`), so the condition is
    the path the target motion itself walks when its root is read back from the feet."""
    if path not in ("root", "odometry"):
        raise UniactInputError(f"path must be 'root' or 'odometry', got {path!r}")
    if not (math.isfinite(min_path) and min_path >= 0):
        raise UniactInputError(f"the minimum path length must be a non-negative number of metres, got {min_path!r}")
    known = {str(r.labels.get("source", "")) for r in corpus.clips}
    if sources is not None and (missing := sorted(set(sources) - known)):
        raise UniactInputError(f"{corpus.root}: no clips of source {', '.join(missing)} (it has {', '.join(sorted(known)) or 'none'})")
    samples = []
    for record in corpus.clips:
        source = str(record.labels.get("source", ""))
        if not (source in sources if sources is not None else is_locomotion(record)):
            continue
        clip = corpus.motion(record)
        if clip.root_pos is None or clip.root_quat is None:
            continue
        travelled = path_length(clip.root_pos[:, :2])
        if travelled < min_path:
            continue
        root_pos, root_quat = clip.root_pos.astype(np.float64), clip.root_quat.astype(np.float64)
        error = odometry_rmse(clip)
        if path == "odometry":
            from uniact_core.odometry import walked_root

            start, yaw = (float(root_pos[0, 0]), float(root_pos[0, 1])), float(yaw_of(root_quat[0]))
            root_pos, root_quat = walked_root(clip.dof_pos, start, yaw)
        root_pos = root_pos - np.array([root_pos[0, 0], root_pos[0, 1], 0.0])  # paths start at the origin, as UA-Net-mini's
        rate = np.diff(np.unwrap(yaw_of(root_quat))) * clip.fps
        speed = np.linalg.norm(np.diff(root_pos[:, :2], axis=0), axis=1) * clip.fps
        motion = MotionClip(clip.dof_pos, clip.fps, root_pos=root_pos, root_quat=root_quat,
                            meta={**clip.meta, "path": path})  # fmt: skip
        labels = {k: record.labels[k] for k in ("source", "start_frame", "licence", "checks") if k in record.labels}
        labels.update({
            "corpus_clip": record.id, "path": path, "path_m": round(travelled, 3),
            "speed_mean": round(float(speed.mean()), 4), "turn_rate_mean": round(float(rate.mean()), 4),
            "turn_rate_abs_mean": round(float(np.abs(rate).mean()), 4), "odometry_rmse_m": round(error, 4),
        })  # fmt: skip
        samples.append(Sample("trajectory", record.group, motion, texts=[TEXT], labels=labels))
    return samples


def write_trajectory_pairs(corpus_dir: str | Path, out: str | Path, sources: Sequence[str] | None = None,
                           min_path: float = MIN_PATH_M, path: str = "root",
                           say: Callable[[str], None] = print) -> Path:  # fmt: skip
    """Write :func:`trajectory_samples` of the corpus at ``corpus_dir`` as a UniAct dataset at
    ``out`` (replaced atomically), splits kept from the corpus."""
    corpus = Dataset(corpus_dir)
    if Path(out).resolve() == Path(corpus_dir).resolve():
        raise UniactInputError(f"{out}: write the pairs beside the corpus, not over it")
    samples = trajectory_samples(corpus, sources, min_path, path)
    if not samples:
        raise UniactInputError(f"{corpus_dir}: no locomotion clip travels {min_path:g} m or more (retargeted pieces so far: "
                               f"{len(corpus.clips)}); run `uniact data real` further first")  # fmt: skip
    splits = {f"trajectory:{s.group}": next(r.split for r in corpus.clips if r.id == s.labels["corpus_clip"]) for s in samples}
    info = {"name": "real-g1-trajectory", "scale": "real", "corpus": str(corpus_dir), "path": path,
            "sources": sorted({s.labels["source"] for s in samples}), "missing": corpus.info.get("missing", [])}  # fmt: skip
    written = write_dataset(out, samples, info, seed=0, splits=splits)
    for split in ("train", "test", "eval"):
        chosen = [s for s in samples if splits[f"trajectory:{s.group}"] == split]
        if chosen:
            say(f"{split}: {len(chosen)} clips, {sum(s.motion.duration for s in chosen):.0f} s, "
                f"{sum(s.labels['path_m'] for s in chosen):.1f} m walked, odometry vs root "
                f"{np.mean([s.labels['odometry_rmse_m'] for s in chosen]):.2f} m RMS")  # fmt: skip
    return written
