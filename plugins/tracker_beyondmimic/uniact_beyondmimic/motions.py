"""Training references for the tracker (DAgger and PPO): whole clips with a root, and the
adaptive start-time sampler of BeyondMimic.

Sources (:func:`reference_library`):

* the real corpus (``uniact data real``): its **train** sources only, pieces of one source joined
  back into whole clips (the corpus stores 10 s pieces; a seam that jumps is a cut);
* a UniAct dataset (UA-Net-mini): its train split;
* composed clips: the upper body of one library clip over the lower body and root of another
  (``uniact_core.dataset.compose``, the paper's composition);
* procedural arm/waist/squat/march references (:mod:`uniact_beyondmimic.references`).

Every :class:`Reference` is at 50 Hz and has a root: its own when the source has one
(``has_root``), else the grounded root of FK (pelvis upright, lowest sole on the floor, at the
origin), which is what a joints-only reference means: stay where you are.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from uniact_core.motion import MotionClip

FPS = 50.0
#: Largest joint jump (rad) between the last frame of a corpus piece and the first of the next
#: for the two to be one clip (pieces are retargeted separately; a bigger jump is a cut).
SEAM_RAD = 0.3


@dataclass
class Reference:
    """One training reference at :data:`FPS`: joints, their velocities and a root."""

    name: str
    dof_pos: np.ndarray  # [T, 29]
    dof_vel: np.ndarray  # [T, 29]
    root_pos: np.ndarray  # [T, 3]
    root_quat: np.ndarray  # [T, 4] wxyz
    has_root: bool
    source: str = ""

    @property
    def num_frames(self) -> int:
        return len(self.dof_pos)

    def clip(self, start: int = 0, stop: int | None = None, with_root: bool | None = None) -> MotionClip:
        """Frames ``[start, stop)`` as a :class:`MotionClip` (with the root only when it is the
        reference's own, unless ``with_root`` says otherwise)."""
        keep = self.has_root if with_root is None else with_root
        sl = slice(start, stop)
        return MotionClip(self.dof_pos[sl].astype(np.float32), FPS,
                          root_pos=self.root_pos[sl].astype(np.float32) if keep else None,
                          root_quat=self.root_quat[sl].astype(np.float32) if keep else None,
                          meta={"name": self.name, "start": start})  # fmt: skip


def _kinematics():
    from uniact_core.kinematics import G1Kinematics

    global _KIN
    if _KIN is None:
        _KIN = G1Kinematics()
    return _KIN


_KIN = None


def from_clip(clip: MotionClip, name: str, source: str = "") -> Reference:
    """A :class:`Reference` of any clip: resampled to 50 Hz (slerp for the root orientation),
    grounded FK root when it has none."""
    from uniact_core.dataset.formats import resample

    clip = resample(clip, FPS)
    q = clip.dof_pos.astype(np.float64)
    if clip.root_pos is not None and clip.root_quat is not None:
        root_pos, root_quat, has_root = clip.root_pos.astype(np.float64), clip.root_quat.astype(np.float64), True
        root_quat = root_quat / np.linalg.norm(root_quat, axis=1, keepdims=True)
    else:
        root_pos, root_quat = _kinematics().ground_root(q)
        has_root = False
    vel = np.gradient(q, 1.0 / FPS, axis=0) if len(q) > 1 else np.zeros_like(q)
    return Reference(name, q, vel, np.asarray(root_pos, np.float64), np.asarray(root_quat, np.float64), has_root, source)


def real_corpus_clips(folder: str | Path, split: str = "train", skip: tuple[str, ...] = ()) -> list[MotionClip]:
    """The real corpus's clips of ``split`` with the pieces of one source joined into whole clips;
    sources whose name starts with one of ``skip`` are left out."""
    from uniact_core.dataset import Dataset

    dataset = Dataset(folder)
    by_source: dict[str, list] = {}
    for record in dataset.select(modality="motion", split=split):
        source = str(record.labels.get("source", record.group))
        if not source.startswith(tuple(skip)):
            by_source.setdefault(source, []).append(record)
    clips: list[MotionClip] = []
    for source, records in sorted(by_source.items()):
        records.sort(key=lambda r: int(r.labels.get("start_frame", 0)))
        run: list[MotionClip] = []
        end = None
        for record in records:
            clip = dataset.motion(record)
            start = int(record.labels.get("start_frame", 0))
            joins = (run and end == start and clip.fps == run[-1].fps
                     and np.abs(clip.dof_pos[0] - run[-1].dof_pos[-1]).max() < SEAM_RAD)  # fmt: skip
            if run and not joins:
                clips.append(_join(run, source))
                run = []
            run.append(clip)
            end = start + clip.num_frames
        if run:
            clips.append(_join(run, source))
    return clips


def _join(pieces: list[MotionClip], source: str) -> MotionClip:
    cat = lambda xs: None if any(x is None for x in xs) else np.concatenate(xs)
    return MotionClip(np.concatenate([p.dof_pos for p in pieces]), pieces[0].fps,
                      root_pos=cat([p.root_pos for p in pieces]), root_quat=cat([p.root_quat for p in pieces]),
                      meta={"source": source})  # fmt: skip


def dataset_references(folder: str | Path) -> list[Reference]:
    """Train-split motions of a UniAct dataset directory (UA-Net-mini) as references."""
    from uniact_core.dataset import Dataset

    dataset = Dataset(folder)
    out = []
    for record in dataset.select(modality=None, split="train"):
        if record.motion is None:
            continue
        clip = dataset.motion(record)
        if clip.num_frames >= clip.fps:  # at least one second
            out.append(from_clip(clip, record.id, f"{Path(folder).name}:{record.modality}"))
    return out


@dataclass
class LibraryConfig:
    real: str | None = None  # real corpus directory (train sources)
    data: str | None = None  # UniAct dataset directory (train split), e.g. UA-Net-mini
    composed: int = 0  # composed upper/lower-body references to add
    procedural: int = 0  # procedural references to add
    procedural_seconds: float = 10.0
    max_dataset_clips: int | None = None  # cap on --data clips (seeded pick), e.g. for tiny tests
    # real sources left out by name prefix, e.g. "climb-": climbing onto boxes retargeted on flat
    # ground rises 0.25 m into the air within 0.2 s, which no tracker can follow
    skip_sources: tuple[str, ...] = ()
    seed: int = 0


def reference_library(config: LibraryConfig) -> list[Reference]:
    """All training references of ``config``, in a deterministic order (seeded picks)."""
    from uniact_beyondmimic.references import random_reference
    from uniact_core.dataset.compose import compose_body_parts

    rng = np.random.default_rng([config.seed, 7])
    refs: list[Reference] = []
    if config.real:
        for i, clip in enumerate(real_corpus_clips(config.real, skip=config.skip_sources)):
            refs.append(from_clip(clip, f"real:{clip.meta['source']}:{i}", "real"))
    if config.data:
        data = dataset_references(config.data)
        if config.max_dataset_clips is not None and len(data) > config.max_dataset_clips:
            data = [data[i] for i in sorted(rng.choice(len(data), config.max_dataset_clips, replace=False))]
        refs += data
    base = list(refs)
    for i in range(config.composed if len(base) >= 2 else 0):
        a, b = rng.choice(len(base), 2, replace=False)
        upper, lower = base[a], base[b]
        n = min(lower.num_frames, round(10 * FPS))
        clip = compose_body_parts(upper.clip(0, n, with_root=False), lower.clip(0, n, with_root=lower.has_root))
        refs.append(from_clip(clip, f"composed:{upper.name}+{lower.name}", "composed"))
    for i in range(config.procedural):
        refs.append(from_clip(random_reference(rng, config.procedural_seconds), f"procedural:{i}", "procedural"))
    return refs


#: Default share of episodes per source kind (the real corpus is minutes, UA-Net-mini hours: by
#: frame count alone the real motion the tracker must learn would be a few per cent).
SOURCE_SHARES = {"real": 0.4, "dataset": 0.3, "composed": 0.15, "procedural": 0.15}


def source_weights(refs: list[Reference], shares: dict[str, float] | None = None) -> list[float]:
    """Per-frame weight of each reference so that each source kind gets its share of the start
    times (kinds absent from ``refs`` give theirs to the others)."""
    shares = shares or SOURCE_SHARES
    kind = [r.source if r.source in ("real", "composed", "procedural") else "dataset" for r in refs]
    frames: dict[str, int] = {}
    for k, r in zip(kind, refs):
        frames[k] = frames.get(k, 0) + r.num_frames
    return [shares.get(k, 0.0) / frames[k] for k in kind]


@dataclass
class AdaptiveSampler:
    """BeyondMimic's adaptive sampling of start times: every reference is cut into 1 s bins; a
    bin's weight is an EMA of the failures seen there, smoothed backwards over the next bins (an
    episode should start a little before where the robot falls), mixed with a uniform floor."""

    lengths: list[int]  # frames per reference
    weights: list[float] | None = None  # per reference, per frame: the base (uniform-part) distribution
    bin_frames: int = round(FPS)
    alpha: float = 0.1  # EMA rate of a bin's failure rate
    uniform: float = 0.1  # share of the uniform distribution
    kernel: tuple[float, ...] = (1.0, 0.5, 0.25)  # weight of the failure rate 0, 1, 2 bins later
    failure: np.ndarray = field(init=False)
    offsets: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        bins = [max(1, -(-n // self.bin_frames)) for n in self.lengths]
        self.offsets = np.concatenate([[0], np.cumsum(bins)]).astype(np.int64)
        self.failure = np.zeros(int(self.offsets[-1]))
        w = np.ones(len(self.lengths)) if self.weights is None else np.asarray(self.weights, dtype=np.float64)
        self.base = np.repeat(w, np.diff(self.offsets))
        self.base = self.base / self.base.sum()

    def probabilities(self) -> np.ndarray:
        smooth = np.zeros_like(self.failure)
        for r in range(len(self.lengths)):
            a, b = self.offsets[r], self.offsets[r + 1]
            f = self.failure[a:b]
            for k, w in enumerate(self.kernel):
                if k < len(f):
                    smooth[a : b - k] += w * f[k:]
        uniform = self.base
        total = smooth.sum()
        if total <= 0:
            return uniform
        return (1 - self.uniform) * smooth / total + self.uniform * uniform

    def sample(self, rng: np.random.Generator) -> tuple[int, int]:
        """``(reference index, start frame)``."""
        b = int(rng.choice(len(self.failure), p=self.probabilities()))
        r = int(np.searchsorted(self.offsets, b, side="right") - 1)
        lo = (b - self.offsets[r]) * self.bin_frames
        hi = min(lo + self.bin_frames, self.lengths[r] - 1)
        return r, int(rng.integers(lo, max(lo + 1, hi)))

    def update(self, reference: int, start: int, end: int, failed: bool) -> None:
        """One finished episode over frames ``[start, end]``: the bins it passed count as
        survived, the bin it ended in as failed (or survived)."""
        a = self.offsets[reference]
        first, last = start // self.bin_frames, min(end // self.bin_frames, self.offsets[reference + 1] - a - 1)
        for b in range(first, last + 1):
            hit = float(failed and b == last)
            self.failure[a + b] += self.alpha * (hit - self.failure[a + b])

    def state(self) -> dict:
        return {"failure": self.failure.copy()}

    def load(self, state: dict) -> None:
        if len(state["failure"]) == len(self.failure):
            self.failure[:] = state["failure"]
