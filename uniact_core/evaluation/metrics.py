"""Evaluation metrics of UniAct (paper §5.1 and supplement "Evaluation metrics").

Feature metrics follow the HumanML3D protocol (Guo et al. 2022, ``utils/metrics.py`` of the
text-to-motion code) and take features from :class:`uniact_core.evaluation.Evaluator`:

* :func:`fid` — Fréchet distance between two feature sets (↓).
* :func:`diversity` — mean distance of 300 random pairs (↑).
* :func:`r_precision` — text→motion retrieval top-1/2/3 in batches of 32 (↑).
* :func:`mm_dist` — mean distance between matched instruction and motion features (↓).
* :func:`multimodality` — mean distance between generations for one instruction.
* :func:`replicate` — repeat a seeded measurement, mean ± 95 % interval.

Task metrics: :func:`root_rmse` and :func:`net_heading_change` (trajectory), :func:`genre_score`
and :func:`beat_align_score` (music, ↑), :func:`mpjpe_clips` / :func:`velocity_error_clips` (m,
m/s; the paper's tables show cm, cm/s; on body positions :func:`mpjpe_per_frame` /
:func:`body_velocity_error`, which the judge's :mod:`uniact_core.sim.metrics` reports too) and
:func:`is_success` / :func:`success_rate`;
:func:`bootstrap` intervals over clips for the per-clip ones. Exact definitions: ``docs/EVALUATION.md``.

Everything is numpy; every random choice takes an explicit seed.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import linalg

from uniact_core.motion import MotionClip

Array = np.ndarray

# Success thresholds (supplement, "Evaluation metrics").
TEXT_MPJPE_THRESHOLD_M = 0.8
TRAJECTORY_RMSE_THRESHOLD_M = 1.0


def _features(x: Any, what: str = "features") -> Array:
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2:
        raise ValueError(f"{what} must be [N, D], got shape {x.shape}")
    if not np.isfinite(x).all():
        raise ValueError(f"{what} contain NaN or infinite values")
    return x


# -- FID ----------------------------------------------------------------------------------------


def activation_statistics(features: Any) -> tuple[Array, Array]:
    """Mean ``[D]`` and covariance ``[D, D]`` (``np.cov``, rows are samples) of ``[N, D]`` features."""
    x = _features(features)
    if len(x) < 2:
        raise ValueError("need at least 2 samples for a covariance")
    return x.mean(axis=0), np.cov(x, rowvar=False)


def frechet_distance(mu1: Array, sigma1: Array, mu2: Array, sigma2: Array, eps: float = 1e-6) -> float:
    """Fréchet distance ``|mu1-mu2|² + Tr(S1 + S2 - 2 sqrt(S1 S2))`` between two Gaussians.

    As in the HumanML3D / pytorch-fid code: ``scipy.linalg.sqrtm`` of the product; when it is
    singular (the result is not finite) ``eps·I`` is added to both covariances; a complex result
    with a negligible imaginary part (numerical error) is replaced by its real part.
    """
    mu1, mu2 = np.atleast_1d(np.asarray(mu1, np.float64)), np.atleast_1d(np.asarray(mu2, np.float64))
    sigma1, sigma2 = np.atleast_2d(np.asarray(sigma1, np.float64)), np.atleast_2d(np.asarray(sigma2, np.float64))
    if mu1.shape != mu2.shape or sigma1.shape != sigma2.shape or sigma1.shape != (mu1.size, mu1.size):
        raise ValueError("means and covariances have different or inconsistent shapes")
    diff = mu1 - mu2
    offset = np.eye(sigma1.shape[0]) * eps
    with warnings.catch_warnings():  # a singular product is expected (few samples); handled below
        warnings.simplefilter("ignore", linalg.LinAlgWarning)
        covmean = linalg.sqrtm(sigma1.dot(sigma2))
        if not np.isfinite(covmean).all():
            covmean = linalg.sqrtm((sigma1 + offset).dot(sigma2 + offset))
        if np.iscomplexobj(covmean) and not np.allclose(np.diagonal(covmean).imag, 0, atol=1e-3):
            # Large imaginary parts only come from badly conditioned inputs: use the offset.
            covmean = linalg.sqrtm((sigma1 + offset).dot(sigma2 + offset))
    covmean = np.real(covmean)
    value = float(diff.dot(diff) + np.trace(sigma1) + np.trace(sigma2) - 2.0 * np.trace(covmean))
    return max(value, 0.0)  # tiny negative values are round-off


def fid(features_a: Any, features_b: Any, eps: float = 1e-6) -> float:
    """FID between generated and reference feature sets ``[N, D]`` / ``[M, D]`` (↓)."""
    return frechet_distance(*activation_statistics(features_a), *activation_statistics(features_b), eps=eps)


# -- Diversity, multimodality --------------------------------------------------------------------


def diversity(features: Any, n_pairs: int = 300, seed: int = 0) -> float:
    """Mean Euclidean distance over ``n_pairs`` random pairs (HumanML3D: 300) (↑).

    Two index sets of size ``n_pairs`` are drawn without replacement (with replacement when there
    are fewer than ``n_pairs`` samples), as in HumanML3D's ``calculate_diversity``.
    """
    x = _features(features)
    if len(x) < 2:
        raise ValueError("diversity needs at least 2 samples")
    rng = np.random.default_rng(seed)
    replace = len(x) < n_pairs
    first = rng.choice(len(x), n_pairs, replace=replace)
    second = rng.choice(len(x), n_pairs, replace=replace)
    return float(np.linalg.norm(x[first] - x[second], axis=1).mean())


def multimodality(features: Any, n_pairs: int = 10, seed: int = 0) -> float:
    """Mean distance between pairs of generations for the same instruction.

    ``features`` is ``[C, R, D]``: ``R`` generations (HumanML3D: 30) for each of ``C``
    instructions; ``n_pairs`` (HumanML3D: 10) pairs of repeats are drawn per call, the same
    pairs for every instruction, as in ``calculate_multimodality``.
    """
    x = np.asarray(features, dtype=np.float64)
    if x.ndim != 3 or x.shape[1] < 2:
        raise ValueError(f"multimodality features must be [C, R>=2, D], got {x.shape}")
    rng = np.random.default_rng(seed)
    replace = x.shape[1] < n_pairs
    first = rng.choice(x.shape[1], n_pairs, replace=replace)
    second = rng.choice(x.shape[1], n_pairs, replace=replace)
    return float(np.linalg.norm(x[:, first] - x[:, second], axis=2).mean())


# -- Alignment: R-precision and MM-Dist ------------------------------------------------------------


def euclidean_distance_matrix(a: Any, b: Any) -> Array:
    """``[N, M]`` Euclidean distances between the rows of ``a [N, D]`` and ``b [M, D]``."""
    a, b = _features(a), _features(b)
    d2 = (a * a).sum(1)[:, None] - 2.0 * a @ b.T + (b * b).sum(1)[None, :]
    return np.sqrt(np.maximum(d2, 0.0))


def _batches(n: int, batch_size: int, seed: int | None, drop_last: bool) -> list[Array]:
    order = np.arange(n) if seed is None else np.random.default_rng(seed).permutation(n)
    if n < batch_size:
        raise ValueError(f"R-precision needs at least batch_size={batch_size} pairs, got {n}")
    stop = (n // batch_size) * batch_size if drop_last else n
    return [order[i : i + batch_size] for i in range(0, stop, batch_size)]


def r_precision(
    query_features: Any,
    motion_features: Any,
    batch_size: int = 32,
    top_k: int = 3,
    seed: int | None = 0,
    drop_last: bool = True,
) -> Array:
    """Top-1..``top_k`` retrieval accuracy ``[top_k]`` (↑), HumanML3D protocol.

    Row ``i`` of ``query_features`` (text, or the instruction's stand-in) belongs with row ``i``
    of ``motion_features``. Pairs are split into batches of ``batch_size`` (shuffled with ``seed``;
    ``None`` keeps the order; the incomplete last batch is dropped, as HumanML3D's loader does);
    in each batch every query ranks the 32 motions by Euclidean distance and counts a hit at
    ``k`` when its own motion is among the ``k`` nearest. Chance level is ``k / batch_size``.
    """
    q, m = _features(query_features, "query features"), _features(motion_features, "motion features")
    if q.shape != m.shape:
        raise ValueError(f"query and motion features must match, got {q.shape} and {m.shape}")
    hits = np.zeros(top_k)
    count = 0
    for idx in _batches(len(q), batch_size, seed, drop_last):
        dist = euclidean_distance_matrix(q[idx], m[idx])
        # rank of the true motion: how many motions are strictly nearer (ties count for the query)
        true = np.diagonal(dist)[:, None]
        rank = (dist < true).sum(axis=1)
        for k in range(top_k):
            hits[k] += (rank <= k).sum()
        count += len(idx)
    return hits / count


def mm_dist(query_features: Any, motion_features: Any) -> float:
    """Mean Euclidean distance between matched query and motion features (↓)."""
    q, m = _features(query_features, "query features"), _features(motion_features, "motion features")
    if q.shape != m.shape:
        raise ValueError(f"query and motion features must match, got {q.shape} and {m.shape}")
    return float(np.linalg.norm(q - m, axis=1).mean())


# -- Replications --------------------------------------------------------------------------------


@dataclass
class Replicated:
    """Mean and 95 % interval (``1.96·std/sqrt(n)``, population std as in HumanML3D) of ``n`` runs."""

    mean: Any
    interval: Any
    values: Array

    def __str__(self) -> str:
        if np.ndim(self.mean) == 0:
            return f"{float(self.mean):.4f} ± {float(self.interval):.4f}"
        return ", ".join(f"{m:.4f} ± {c:.4f}" for m, c in zip(np.ravel(self.mean), np.ravel(self.interval)))


def format_value(value: Any, digits: int = 3) -> str:
    """A stored figure as a table cell: ``[mean, interval]`` → "m ± i", a number as it is, None → "-"."""
    if value is None:
        return "-"
    if isinstance(value, (list, tuple)):
        return f"{value[0]:.{digits}f} ± {value[1]:.{digits}f}"
    return f"{value:.{digits}f}" if isinstance(value, (int, float)) else str(value)


def replicate(fn: Callable[[int], Any], n: int = 20, seed: int = 0) -> Replicated | dict[str, Replicated]:
    """Run ``fn(seed_i)`` for ``n`` seeds derived from ``seed``; report mean ± 95 % interval.

    ``fn`` returns a number, an array, or a dict of either (then a dict of :class:`Replicated`
    comes back). The seeds are ``np.random.SeedSequence(seed).generate_state(n)``.
    """
    if n < 1:
        raise ValueError("n must be >= 1")
    seeds = [int(s) for s in np.random.SeedSequence(seed).generate_state(n)]
    results = [fn(s) for s in seeds]

    def summarise(values: Sequence[Any]) -> Replicated:
        v = np.asarray(values, dtype=np.float64)
        return Replicated(v.mean(axis=0), 1.96 * v.std(axis=0) / np.sqrt(n), v)

    if isinstance(results[0], dict):
        return {k: summarise([r[k] for r in results]) for k in results[0]}
    return summarise(results)


# -- Trajectory ------------------------------------------------------------------------------------


def root_rmse(root_pos: Any, target: Any, dims: int = 2) -> float:
    """Root error (m, ↓): ``sqrt(mean_t |p_t - g_t|²)`` over the first ``dims`` coordinates (x, y).

    ``root_pos`` ``[N, >=dims]`` and ``target`` ``[M, >=dims]`` are sampled at the same rate;
    the longer one is cut to the shorter (a robot that fell early is scored on what it did).
    """
    p, g = np.asarray(root_pos, np.float64), np.asarray(target, np.float64)
    if p.ndim != 2 or g.ndim != 2 or p.shape[1] < dims or g.shape[1] < dims:
        raise ValueError(f"root paths must be [N, >={dims}], got {p.shape} and {g.shape}")
    n = min(len(p), len(g))
    if n == 0:
        raise ValueError("empty trajectory")
    d = p[:n, :dims] - g[:n, :dims]
    return float(np.sqrt((d * d).sum(axis=1).mean()))


# -- Music: genre ----------------------------------------------------------------------------------


def _mean_pair_distance(x: Array, y: Array | None = None) -> tuple[float, int]:
    d = euclidean_distance_matrix(x, x if y is None else y)
    if y is None:
        iu = np.triu_indices(len(x), k=1)
        return float(d[iu].sum()), len(iu[0])
    return float(d.sum()), d.size


def genre_distances(features: Any, genres: Sequence[str]) -> tuple[float, float]:
    """(mean distance of dance pairs of the same genre, mean distance of pairs of different genres)."""
    x = _features(features)
    g = np.asarray(list(genres))
    if len(g) != len(x):
        raise ValueError("one genre per feature row")
    labels = sorted(set(g.tolist()))
    same = (0.0, 0)
    cross = (0.0, 0)
    for i, a in enumerate(labels):
        xa = x[g == a]
        if len(xa) >= 2:
            s, c = _mean_pair_distance(xa)
            same = (same[0] + s, same[1] + c)
        for b in labels[i + 1 :]:
            s, c = _mean_pair_distance(xa, x[g == b])
            cross = (cross[0] + s, cross[1] + c)
    if same[1] == 0 or cross[1] == 0:
        raise ValueError("genre score needs >= 2 genres and a genre with >= 2 dances")
    return same[0] / same[1], cross[0] / cross[1]


def genre_score(features: Any, genres: Sequence[str]) -> float:
    """Genre fidelity (↑): mean cross-genre pair distance / mean same-genre pair distance.

    Computed on the features of dances generated from music clips labelled with ``genres``.
    1 means the dances carry no genre information; larger means dances for the same genre are
    closer to each other than to dances for other genres.
    """
    within, between = genre_distances(features, genres)
    return float(between / max(within, 1e-12))


def genre_accuracy(features: Any, genres: Sequence[str], reference_features: Any, reference_genres: Sequence[str]) -> float:
    """Share of generated dances whose nearest reference-genre centroid is their music's genre (↑)."""
    x, r = _features(features), _features(reference_features)
    rg = np.asarray(list(reference_genres))
    labels = sorted(set(rg.tolist()))
    centroids = np.stack([r[rg == lab].mean(axis=0) for lab in labels])
    nearest = np.asarray(labels)[euclidean_distance_matrix(x, centroids).argmin(axis=1)]
    return float((nearest == np.asarray(list(genres))).mean())


# -- Body-position errors ----------------------------------------------------------------------


def pelvis_frame_positions(dof_pos: Array, kinematics=None) -> Array:
    """Body positions ``[N, B, 3]`` (m) of joint angles ``[N, 29]`` relative to the pelvis, in the
    pelvis frame, by G1 FK (default: this thread's :func:`~uniact_core.kinematics.shared_kinematics`).

    FK with the pelvis upright at the origin gives the pelvis frame directly: the same as rotating
    a tracked robot's world positions back by its ``root_quat``, without the robot's root.
    """
    if kinematics is None:
        from uniact_core.kinematics import shared_kinematics

        kinematics = shared_kinematics()
    pos, _ = kinematics.forward(np.asarray(dof_pos, dtype=np.float64))
    return pos - pos[:, :1]


def body_positions_local(clip: MotionClip, kinematics=None) -> Array:
    """Pelvis-relative body positions ``[N, B, 3]`` (m) in the pelvis frame, by G1 FK.

    Clips with ``root_quat`` (tracked robots) are rotated back into their own pelvis frame, so a
    turned or tilted robot is compared by its posture; root-less references have an upright pelvis.
    """
    return pelvis_frame_positions(clip.dof_pos, kinematics)


def mpjpe_per_frame(pred_local: Array, ref_local: Array) -> Array:
    """MPJPE (m) of each frame ``[N]``: mean distance over bodies of pelvis-frame positions
    ``[N, B, 3]`` (:func:`pelvis_frame_positions`); their mean is :func:`uniact_core.kinematics.mpjpe`."""
    return np.linalg.norm(pred_local - ref_local, axis=-1).mean(axis=-1)


def body_velocity_error(pred_local: Array, ref_local: Array, fps: float) -> float:
    """Body-velocity error (m/s, ↓) of pelvis-frame positions ``[N, B, 3]`` at ``fps``: mean over
    frames and bodies of ``|v_pred - v_ref|``, ``v`` by ``np.gradient``; 0 below two frames."""
    if len(pred_local) < 2:
        return 0.0
    dt = 1.0 / fps
    return float(np.linalg.norm(np.gradient(pred_local, dt, axis=0) - np.gradient(ref_local, dt, axis=0), axis=-1).mean())


def _aligned(pred: MotionClip, ref: MotionClip) -> tuple[MotionClip, MotionClip, int]:
    pred = pred.resample(ref.fps)
    n = min(pred.num_frames, ref.num_frames)
    return pred, ref, n


def mpjpe_clips(pred: MotionClip, ref: MotionClip, kinematics=None) -> float:
    """Root-relative MPJPE (m, ↓) over all G1 bodies (:func:`uniact_core.kinematics.mpjpe`).

    ``pred`` is resampled to ``ref.fps``; both are cut to the shorter. ×100 for the paper's cm.
    """
    from uniact_core.kinematics import mpjpe

    pred, ref, n = _aligned(pred, ref)
    return mpjpe(body_positions_local(pred, kinematics)[:n], body_positions_local(ref, kinematics)[:n])


def velocity_error_clips(pred: MotionClip, ref: MotionClip, kinematics=None) -> float:
    """Body-velocity error (m/s, ↓) of two clips (:func:`body_velocity_error` of their
    :func:`body_positions_local`); ×100 for the paper's "Error vel." in cm/s.

    ``pred`` is resampled to ``ref.fps``; both are cut to the shorter.
    """
    pred, ref, n = _aligned(pred, ref)
    if n < 2:
        return 0.0
    a = body_positions_local(pred, kinematics)[:n]
    b = body_positions_local(ref, kinematics)[:n]
    return body_velocity_error(a, b, ref.fps)


# -- Success -----------------------------------------------------------------------------------


SUCCESS_CRITERIA = ("pose", "path", "upright")


def is_success(criterion: str, fell: bool, mpjpe: float | None = None, rmse: float | None = None) -> bool:
    """Paper's success criterion for one trial, by what the instruction asks for.

    ``pose`` (text): no fall and MPJPE < 0.8 m; ``path`` (trajectory): no fall and root RMSE < 1.0 m;
    ``upright`` (music): no fall. ``evaluation.generation.success_criterion`` picks it per condition.
    """
    if criterion not in SUCCESS_CRITERIA:
        raise ValueError(f"unknown success criterion {criterion!r} ({', '.join(SUCCESS_CRITERIA)})")
    if fell:
        return False
    if criterion == "pose":
        if mpjpe is None:
            raise ValueError("pose success needs the MPJPE (m)")
        return bool(mpjpe < TEXT_MPJPE_THRESHOLD_M)
    if criterion == "path":
        if rmse is None:
            raise ValueError("path success needs the root RMSE (m)")
        return bool(rmse < TRAJECTORY_RMSE_THRESHOLD_M)
    return True


def success_rate(successes: Sequence[bool]) -> float:
    """Percentage (0–100) of successful trials (↑)."""
    s = np.asarray(list(successes), dtype=bool)
    if s.size == 0:
        raise ValueError("no trials")
    return float(100.0 * s.mean())


# -- Intervals over clips --------------------------------------------------------------------------


def bootstrap(statistic: Callable[[Array], float], n_items: int, n: int = 1000, seed: int = 0) -> Replicated:
    """``statistic(indices)`` on all ``n_items`` items, with a 95 % percentile-bootstrap interval.

    Per-clip task metrics (Beat Align Score, root error, turn correlation) have no random batches
    to replicate: their uncertainty is which clips the test split happened to hold, so clips are
    resampled with replacement ``n`` times. ``interval`` is half the width of the 2.5–97.5
    percentile range (a ``mean ± interval`` like :func:`replicate`'s); resamples where the statistic
    is undefined (NaN, e.g. a correlation of a constant resample) are left out.
    """
    if n_items < 1:
        raise ValueError("bootstrap needs at least one item")
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xB005]))
    full = float(statistic(np.arange(n_items)))
    values = np.array([statistic(rng.integers(0, n_items, n_items)) for _ in range(n)], dtype=np.float64)
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return Replicated(full, float("nan"), values)
    lo, hi = np.percentile(values, [2.5, 97.5])
    return Replicated(full, float(hi - lo) / 2.0, values)


def bootstrap_mean(values: Sequence[float], n: int = 1000, seed: int = 0) -> Replicated:
    """Mean of per-clip values ± 95 % bootstrap interval (:func:`bootstrap`)."""
    v = np.asarray(values, dtype=np.float64)
    return bootstrap(lambda idx: float(v[idx].mean()), len(v), n, seed)


def pearson(a: Any, b: Any) -> float:
    """Pearson correlation of two equal-length series; NaN when either is constant."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    if a.shape != b.shape or a.ndim != 1 or len(a) < 2:
        raise ValueError(f"pearson needs two 1-D series of one length >= 2, got {a.shape} and {b.shape}")
    a, b = a - a.mean(), b - b.mean()
    denom = np.sqrt((a * a).sum() * (b * b).sum())
    return float((a * b).sum() / denom) if denom > 1e-12 else float("nan")


# -- Trajectory: turns -----------------------------------------------------------------------------


def net_heading_change(path: Any, fps: float, window_s: float = 1.0, still_m: float = 0.05) -> float:
    """Net change (rad, unwrapped, + = left) of a root path's direction of travel, first to last.

    The direction is that of the displacement over ``window_s``: a walking pelvis sways sideways
    within every step, and over two steps the sway cancels. A window's direction is the tangent at
    its middle, so the change is counted from ``window_s / 2`` after the start to as long before
    the end (a steady 10 s turn reads 90 % of its size). Windows that move less than
    ``still_m`` (standing, turning on the spot) have no direction and are skipped. The same
    function measures the target path and a motion's odometry path, so the two are comparable
    whatever the walk faces (the trajectory tokens encode travel, not facing).
    """
    p = np.asarray(path, dtype=np.float64)[:, :2]
    k = max(1, round(window_s * fps))
    if len(p) <= k:
        return 0.0
    disp = p[k:] - p[:-k]
    moving = np.linalg.norm(disp, axis=1) > still_m
    if moving.sum() < 2:
        return 0.0
    heading = np.unwrap(np.arctan2(disp[moving, 1], disp[moving, 0]))
    return float(heading[-1] - heading[0])


# -- Music: Beat Align Score (AIST++ / Bailando) ---------------------------------------------------

#: Bailando's ``BA``: ``exp(-d² / 2 / 9)`` with d in frames of AIST++'s 60 fps, i.e. σ = 3 frames = 50 ms.
BAS_SIGMA_S = 3.0 / 60.0
#: Bailando's ``calc_db``: ``gaussian_filter(kinetic_vel, 5)`` at 60 fps, i.e. 5 frames = 83 ms.
BEAT_SMOOTH_S = 5.0 / 60.0


def joint_speed(clip: MotionClip, kinematics=None) -> Array:
    """Mean speed (m/s) of the G1's bodies relative to the pelvis between consecutive frames ``[N-1]``:
    the AIST++ "kinetic velocity" of keypoints, with the robot's FK bodies as keypoints."""
    pos = body_positions_local(clip, kinematics)
    return np.linalg.norm(np.diff(pos, axis=0), axis=2).mean(axis=1) * clip.fps


def local_minima(x: Any) -> Array:
    """Positions of the strict local minima of a series, a flat bottom counted once at its centre.

    ``scipy.signal.argrelextrema(x, np.less)`` (Bailando's call) misses a minimum that falls exactly
    midway between two samples — they tie — which is where a pose held on a beat of a
    frame-aligned beat grid puts it. A constant series has none."""
    x = np.asarray(x, dtype=np.float64)
    if len(x) < 3:
        return np.zeros(0)
    change = np.flatnonzero(np.diff(x) != 0) + 1
    starts = np.concatenate([[0], change])
    ends = np.concatenate([change, [len(x)]]) - 1
    values = x[starts]
    inner = np.arange(1, len(starts) - 1)
    low = inner[(values[inner] < values[inner - 1]) & (values[inner] < values[inner + 1])]
    return (starts[low] + ends[low]) / 2.0


def kinematic_beats(clip: MotionClip, smooth_s: float = BEAT_SMOOTH_S, kinematics=None) -> Array:
    """Times (s) of the local minima of the smoothed joint speed: the moments a dance "hits" a pose."""
    from scipy.ndimage import gaussian_filter1d

    if clip.num_frames < 4:
        return np.zeros(0)
    speed = gaussian_filter1d(joint_speed(clip, kinematics), smooth_s * clip.fps)
    # speed[i] is the motion between frames i and i+1: its time is the midpoint
    return (local_minima(speed) + 0.5) / clip.fps


def beat_align_score(kinematic: Any, music: Any, sigma_s: float = BAS_SIGMA_S) -> float:
    """Beat Align Score (↑, in [0, 1]): mean over kinematic beats of ``exp(-d² / 2σ²)``, d the
    distance (s) to the nearest music beat (AIST++'s definition, Li et al. 2021, eq. 5). A motion
    with no kinematic beat (it never slows down, or never moves) scores 0."""
    k, m = np.asarray(kinematic, np.float64).ravel(), np.asarray(music, np.float64).ravel()
    if len(m) == 0:
        raise ValueError("beat_align_score needs at least one music beat")
    if len(k) == 0:
        return 0.0
    d = np.abs(k[:, None] - m[None, :]).min(axis=1)
    return float(np.exp(-(d**2) / (2 * sigma_s**2)).mean())


def beat_align_scores(clip: MotionClip, music_beats: Any, sigma_s: float = BAS_SIGMA_S) -> dict[str, float]:
    """BAS of ``clip`` against ``music_beats`` (s), and of the same dance delayed by half the music's
    median beat interval: the control, which keeps every property of the dance but its phase."""
    m = np.asarray(music_beats, np.float64).ravel()
    k = kinematic_beats(clip)
    half = 0.5 * float(np.median(np.diff(m))) if len(m) >= 2 else 0.0
    return {"bas": beat_align_score(k, m, sigma_s), "bas_half_beat": beat_align_score(k + half, m, sigma_s)}
