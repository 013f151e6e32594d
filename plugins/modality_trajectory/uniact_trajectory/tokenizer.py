"""Trajectory tokens (paper §3.2).

The root path is resampled to 5 FPS. At each step ``i`` the displacement is expressed in the
previous step's heading frame, ``r_i = R_{i-1}^T (p_i - p_{i-1})``; its angle is the heading
change, quantized into 6° bins centred on multiples of 6° (code 0 = straight on, 30 = turn
back), 60 codes in all. Steps shorter than ``still_threshold`` keep the heading (code 0), so
standing still never produces spurious turns. Speed is not coded: ``decode`` rebuilds a path
from a given step length.

Beyond the paper, a tokenizer read from a directory (``TrajectoryTokenizer.at(DIR)``, ``DIR/trajectory.json``
with ``speed_bins`` and ``speed_bin_width``) also codes each step's speed: code = speed bin × 60 +
heading code, bin 0 for a still step, then bins of ``speed_bin_width`` m/s (the last one open).
Heading codes alone leave a walk that follows every code at the mean speed 0.55–0.78 m off its
path on UA-Net-mini (``bench/bench_trajectory_codes.py``).
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from uniact_core import limits
from uniact_core.errors import UniactInputError
from uniact_core.rotations import yaw_of
from uniact_core.tokenizer import Instruction, MessageContext, ModalityTokenizer

TOKEN_FPS = 5.0
BIN_DEGREES = 6.0
NUM_BINS = round(360.0 / BIN_DEGREES)
CONFIG_FILE = "trajectory.json"
SPEED_BIN_WIDTH = 0.25  # m/s per speed bin of a speed-coding tokenizer, unless its directory says otherwise
MAX_POINTS = 1_000_000  # a path this long (~9 h at 30 Hz) is a mistake, not a walk; also bounds the 5 FPS resampling


def _check_coordinates(points: np.ndarray, what: str) -> None:
    """Finite and within a few km of the origin: 1e300 m is a unit mistake, not a walk."""
    bad = ~np.isfinite(points).all(axis=1)
    if bad.any():
        raise UniactInputError(f"{what} has NaN or infinite values (first at point {int(np.argmax(bad))})")
    far = np.abs(points[:, :2]).max(axis=1) > limits.MAX_COORDINATE_M
    if far.any():
        raise UniactInputError(
            f"{what} point {int(np.argmax(far))} is more than {limits.MAX_COORDINATE_M:g} m from the origin "
            "(positions are metres)"
        )


def _samples_at_token_rate(duration: float, what: str, limit: int = MAX_POINTS) -> int:
    """5 FPS samples the tokenizer will allocate for ``duration`` s; checked before allocating."""
    n = duration * TOKEN_FPS
    if not math.isfinite(n) or n > limit:
        raise UniactInputError(f"{what} lasts {duration:.4g} s: {n:.3g} points at {TOKEN_FPS:g} FPS; the limit is {limit:,}")
    return int(n)


@dataclass
class Trajectory:
    """A root path on the floor: ``positions [N, 2|3]`` (m) sampled at ``fps``.

    ``heading`` (rad) is the initial facing direction; if ``None`` it is the direction of the
    first step that moves.
    """

    positions: np.ndarray
    fps: float
    heading: float | None = None

    def __post_init__(self) -> None:
        positions = np.asarray(self.positions, dtype=np.float64)
        if positions.ndim != 2 or positions.shape[1] not in (2, 3):
            raise UniactInputError(f"trajectory positions must have shape [N, 2] or [N, 3], got {list(positions.shape)}")
        if len(positions) < 2:
            raise UniactInputError(f"trajectory needs at least 2 points, got {len(positions)}")
        if len(positions) > MAX_POINTS:
            raise UniactInputError(f"trajectory has {len(positions)} points; the limit is {MAX_POINTS}")
        _check_coordinates(positions, "trajectory")
        self.fps = limits.number(self.fps, "trajectory fps", 0.0, limits.MAX_FPS, low_open=True)
        _samples_at_token_rate((len(positions) - 1) / self.fps, "trajectory")
        if self.heading is not None:
            self.heading = limits.number(self.heading, "trajectory heading")
        self.positions = positions[:, :2]

    @property
    def duration(self) -> float:
        return (len(self.positions) - 1) / self.fps

    @classmethod
    def from_waypoints(cls, waypoints: np.ndarray, speed: float, heading: float | None = None,
                       max_points: int = MAX_POINTS) -> Trajectory:  # fmt: skip
        """Walk the polyline through ``waypoints`` at constant ``speed`` (m/s), sampled at 5 FPS
        (at most ``max_points`` samples, checked before they are allocated)."""
        points = np.asarray(waypoints, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] not in (2, 3) or len(points) < 2:
            raise UniactInputError(f"waypoints must have shape [N>=2, 2|3], got {list(points.shape)}")
        if len(points) > max_points:
            raise UniactInputError(f"trajectory has {len(points)} waypoints; the limit is {max_points:,}")
        _check_coordinates(points, "waypoints")
        speed = limits.number(speed, "speed (m/s)", limits.MIN_SPEED, limits.MAX_SPEED)
        points = points[:, :2]
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        if arc[-1] <= 0:
            raise UniactInputError("waypoints do not move: the path has zero length")
        # The resampled path's size follows from length / speed: check it before np.arange allocates it.
        _samples_at_token_rate(arc[-1] / speed, "the walk through these waypoints", max_points)
        steps = np.arange(0.0, arc[-1] + 1e-9, speed / TOKEN_FPS)
        if steps[-1] < arc[-1]:
            steps = np.append(steps, arc[-1])
        path = np.stack([np.interp(steps, arc, points[:, k]) for k in range(2)], axis=1)
        return cls(path, TOKEN_FPS, heading)


def _wrap(angle: np.ndarray | float) -> np.ndarray:
    return (np.asarray(angle) + math.pi) % (2 * math.pi) - math.pi


class TrajectoryStreamEncoder:
    """Encodes a path that arrives in pieces (or is too long to hold twice in memory).

    ``push(points)`` takes the next points at the stream's ``fps`` and returns the codes that
    became complete; concatenating every ``push`` gives exactly ``TrajectoryTokenizer.encode``
    of the whole path.
    """

    def __init__(self, fps: float, heading: float | None = None, still_threshold: float = 0.02,
                 speed_bins: int = 1, speed_bin_width: float = SPEED_BIN_WIDTH):  # fmt: skip
        if not (math.isfinite(fps) and fps > 0):
            raise UniactInputError(f"trajectory fps must be a positive number, got {fps!r}")
        self.fps = float(fps)
        self.still_threshold = still_threshold
        self.speed_bins = speed_bins
        self.speed_bin_width = speed_bin_width
        self._heading = heading
        self._count = 0  # input points seen
        self._last_point: np.ndarray | None = None  # last input point (for interpolation)
        self._next_sample = 0  # index of the next 5 FPS sample
        self._prev_sample: np.ndarray | None = None

    def push(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] not in (2, 3):
            raise UniactInputError(f"trajectory positions must have shape [N, 2] or [N, 3], got {list(points.shape)}")
        bad = ~np.isfinite(points).all(axis=1)
        if bad.any():
            raise UniactInputError(f"trajectory has NaN or infinite positions (first at point {self._count + int(np.argmax(bad))})")
        if len(points) == 0:
            return np.zeros(0, dtype=np.int64)
        times = (self._count + np.arange(len(points))) / self.fps
        points = points[:, :2]
        if self._last_point is not None:  # interpolate across the seam between pushes
            times = np.concatenate([[(self._count - 1) / self.fps], times])
            points = np.concatenate([self._last_point[None], points])
        self._count += len(points) - (self._last_point is not None)
        self._last_point = points[-1]
        last_sample = math.floor(times[-1] * TOKEN_FPS + 1e-9)
        sample_times = np.arange(self._next_sample, last_sample + 1) / TOKEN_FPS
        self._next_sample = last_sample + 1
        samples = np.stack([np.interp(sample_times, times, points[:, k]) for k in range(2)], axis=1)
        return self._codes(samples)

    def _codes(self, samples: np.ndarray) -> np.ndarray:
        codes = []
        for point in samples:
            if self._prev_sample is not None:
                step = point - self._prev_sample
                length = float(np.hypot(*step))
                speed_bin = 0
                if length >= self.still_threshold:
                    if self.speed_bins > 1:
                        speed_bin = 1 + min(int(length * TOKEN_FPS / self.speed_bin_width), self.speed_bins - 2)
                    direction = math.atan2(step[1], step[0])
                    if self._heading is None:
                        self._heading = direction
                    # r_i = R_{i-1}^T (p_i - p_{i-1}); its angle is the heading change. R_{i-1} is the
                    # heading the codes so far imply, not the true one: rounding each change on its
                    # own would drop every turn gentler than half a bin (a 5 m circle at 1 m/s turns
                    # 2.3° per sample and would encode as a straight line) and let errors add up.
                    code = round(math.degrees(float(_wrap(direction - self._heading))) / BIN_DEGREES)
                    self._heading = float(_wrap(self._heading + math.radians(code * BIN_DEGREES)))
                else:
                    code = 0
                codes.append(speed_bin * NUM_BINS + code % NUM_BINS)
            self._prev_sample = point
        return np.asarray(codes, dtype=np.int64)


class TrajectoryTokenizer(ModalityTokenizer):
    name = "trajectory"
    token_rate = TOKEN_FPS
    order = 30
    increment_cycle = NUM_BINS  # heading changes (a speed bin rides above them)
    evaluation_category = "trajectory"  # UA-Net-mini's walks
    # the paper's Table 1, trajectory rows: FID, Diversity, MM-Dist, R@1/2/3 %, root error m, Genre, success %
    paper_table1: ClassVar[dict[str, tuple[float | None, ...]]] = {
        "Ours": (0.77, 3.01, 1.77, 56.15, 65.26, 71.43, 0.151, None, 97.3),
        "Ours (0.25× codes)": (0.80, 3.02, 1.78, 55.60, 60.32, 65.89, 0.195, None, 94.3),
        "Ours (2× downsamp.)": (0.79, 3.13, 1.82, 54.18, 63.15, 69.90, 0.163, None, 95.8),
        "BeyondMimic+MDM (best baseline)": (2.58, 3.53, 2.65, 12.33, 17.23, 27.16, 1.284, None, 35.2),
    }
    paper_table1_position = 1

    def __init__(self, still_threshold: float = 0.02, speed_bins: int = 1, speed_bin_width: float = SPEED_BIN_WIDTH,
                 checkpoint: Path | None = None):  # fmt: skip
        self.still_threshold = still_threshold
        bins = limits.number(speed_bins, "speed_bins", 1, 64)
        if bins != int(bins):
            raise UniactInputError(f"speed_bins must be a whole number, got {speed_bins!r}")
        self.speed_bins = int(bins)
        self.speed_bin_width = limits.number(speed_bin_width, "speed_bin_width (m/s)", 0.0, limits.MAX_SPEED, low_open=True)
        self.checkpoint = checkpoint

    @property
    def codebook_size(self) -> int:
        return NUM_BINS * self.speed_bins

    def at(self, checkpoint: str | os.PathLike) -> TrajectoryTokenizer:
        """The tokenizer configured by ``checkpoint/trajectory.json`` (``speed_bins``, ``speed_bin_width``)."""
        config_file = Path(checkpoint) / CONFIG_FILE
        if not config_file.is_file():
            raise UniactInputError(f"{checkpoint}: no {CONFIG_FILE} (a trajectory tokenizer directory holds one)")
        config = limits.loads_json(config_file.read_bytes(), str(config_file))
        if not isinstance(config, dict):
            raise UniactInputError(f"{config_file}: expected a JSON object")
        return type(self)(self.still_threshold, config.get("speed_bins", 1), config.get("speed_bin_width", SPEED_BIN_WIDTH),
                          Path(checkpoint))  # fmt: skip

    def weights(self) -> dict[str, str] | None:
        if self.checkpoint is None:
            return None
        return {"checkpoint": str(Path(self.checkpoint).resolve()), "sha256": self._config_digest}

    @cached_property
    def _config_digest(self) -> str | None:
        from uniact_core.resume import file_digest

        return file_digest(Path(self.checkpoint) / CONFIG_FILE)

    def describe(self) -> dict[str, Any]:
        return {"speed_bins": self.speed_bins, **({"checkpoint": str(self.checkpoint)} if self.checkpoint else {})}

    def _stream(self, fps: float, heading: float | None) -> TrajectoryStreamEncoder:
        return TrajectoryStreamEncoder(fps, heading, self.still_threshold, self.speed_bins, self.speed_bin_width)

    def step_lengths(self, codes: np.ndarray, default: float | np.ndarray) -> np.ndarray:
        """Metres per 5 FPS step that ``codes`` imply: the speed bin's centre (the last, open bin half a
        width past its start; 0 when still), or ``default`` (one length, or one per code) where the
        codes carry no speed."""
        bins = np.asarray(codes) // NUM_BINS
        if self.speed_bins == 1:
            return np.broadcast_to(np.asarray(default, dtype=np.float64), bins.shape)
        return np.where(bins == 0, 0.0, (bins - 0.5) * self.speed_bin_width / TOKEN_FPS)

    def _coerce(self, raw: Any) -> Trajectory:
        if isinstance(raw, Trajectory):
            return raw
        if isinstance(raw, (str, os.PathLike)):
            return self.load(raw)
        if isinstance(raw, tuple) and len(raw) == 2:
            return Trajectory(raw[0], raw[1])
        raise UniactInputError(
            f"trajectory input must be a Trajectory, a (positions, fps) pair or a file path, got {type(raw).__name__}"
        )

    def encode(self, raw: Any) -> np.ndarray:
        trajectory = self._coerce(raw)
        if trajectory.duration < 1.0 / TOKEN_FPS:
            raise UniactInputError(
                f"trajectory lasts {trajectory.duration:.3f} s; at least {1 / TOKEN_FPS:.1f} s is needed for one token"
            )
        return self._stream(trajectory.fps, trajectory.heading).push(trajectory.positions)

    def encode_stream(self, chunks: Iterable[np.ndarray], fps: float, heading: float | None = None) -> Iterator[np.ndarray]:
        stream = self._stream(fps, heading)
        for chunk in chunks:
            yield stream.push(chunk)

    def decode(self, codes: np.ndarray, step_length: float | np.ndarray = 0.16, start: tuple[float, float] = (0.0, 0.0),
               heading: float = 0.0) -> Trajectory:  # fmt: skip
        """Rebuild a 5 FPS path: each code turns the heading, then one step of its speed bin's length
        (:meth:`step_lengths`; ``step_length`` m, one or one per code, where the codes carry no speed)."""
        codes = self.check_codes(codes)
        turns = codes % NUM_BINS
        changes = np.where(turns > NUM_BINS // 2, turns - NUM_BINS, turns) * math.radians(BIN_DEGREES)
        headings = heading + np.cumsum(changes)
        steps = self.step_lengths(codes, step_length)[:, None] * np.stack([np.cos(headings), np.sin(headings)], axis=1)
        path = np.concatenate([np.asarray(start, dtype=np.float64)[None], np.asarray(start) + np.cumsum(steps, axis=0)])
        return Trajectory(path, TOKEN_FPS, heading)

    def dataset_inputs(self, dataset, record) -> list[Trajectory]:
        clip = dataset.motion(record)
        if record.modality != "trajectory" or clip.root_pos is None:
            return []
        heading = None
        if clip.root_quat is not None:
            heading = float(yaw_of(clip.root_quat[0]))
        return [Trajectory(clip.root_pos[:, :2], clip.fps, heading)]

    def instruction(self) -> Instruction:
        return Instruction("trajectory", "Root path to walk: JSON ({positions, fps} or {waypoints, speed}) or CSV.")

    def to_message(self, value: str) -> dict[str, Any]:
        from uniact_trajectory.instruction import to_message

        return to_message(self.load(value))

    def from_message(self, value: Any, context: MessageContext) -> Trajectory:
        from uniact_trajectory.instruction import from_message

        return from_message(self, value, context)

    def target_path(self, raw: Any) -> np.ndarray:
        return np.asarray(self._coerce(raw).positions, dtype=np.float64)[:, :2]

    def load(self, path: str | os.PathLike) -> Trajectory:
        """Read ``.json`` (``{"fps", "positions"}`` or ``{"waypoints", "speed"}``) or ``.csv``
        (columns ``t,x,y`` — rate from the timestamps — or ``x,y`` with a ``speed`` column / header value)."""
        path = Path(path)
        if not path.is_file():
            raise UniactInputError(f"{path}: trajectory file not found")
        if path.stat().st_size > limits.MAX_FILE_BYTES:
            raise UniactInputError(f"{path}: {path.stat().st_size:,} bytes; a trajectory file is at most {limits.MAX_FILE_BYTES:,}")
        try:
            if path.suffix.lower() == ".json":
                try:
                    spec = limits.loads_json(path.read_bytes(), "the file")
                except UniactInputError as exc:
                    raise UniactInputError(f"{path}: cannot read trajectory ({exc})") from None
                return self._from_mapping(spec, path)
            if path.suffix.lower() == ".csv":
                return self._from_csv(path)
        except (ValueError, KeyError, TypeError) as exc:
            if isinstance(exc, UniactInputError):
                raise
            raise UniactInputError(f"{path}: cannot read trajectory ({exc})") from exc
        raise UniactInputError(f"{path}: unknown trajectory format {path.suffix!r}; use .json or .csv")

    @staticmethod
    def _from_mapping(spec: Any, path: Path) -> Trajectory:
        if not isinstance(spec, dict):
            raise UniactInputError(f"{path}: expected a JSON object with 'positions'+'fps' or 'waypoints'+'speed', got {type(spec).__name__}")
        heading = spec.get("heading")
        if "positions" in spec:
            return Trajectory(_points(spec["positions"], path), spec.get("fps"), heading)
        if "waypoints" in spec:
            return Trajectory.from_waypoints(_points(spec["waypoints"], path), spec.get("speed"), heading)
        raise UniactInputError(f"{path}: expected keys 'positions'+'fps' or 'waypoints'+'speed'")

    @staticmethod
    def _from_csv(path: Path) -> Trajectory:
        with open(path, newline="") as handle:
            rows = list(csv.DictReader(line for line in handle if not line.startswith("#")))
        if not rows:
            raise UniactInputError(f"{path}: no rows")
        columns = set(rows[0])
        if not {"x", "y"} <= columns:
            raise UniactInputError(f"{path}: needs columns x,y (found {sorted(columns)})")
        xy = np.array([[float(r["x"]), float(r["y"])] for r in rows])
        if "t" in columns:
            t = np.array([float(r["t"]) for r in rows])
            if not np.isfinite(t).all() or np.any(np.diff(t) <= 0):
                raise UniactInputError(f"{path}: timestamps must increase strictly")
            _check_coordinates(xy, f"{path}")
            _samples_at_token_rate(t[-1] - t[0], f"{path}")  # before the uniform grid is allocated
            # Arbitrary timestamps: resample onto a uniform 5 FPS grid before tokenizing.
            grid = np.arange(t[0], t[-1] + 1e-9, 1.0 / TOKEN_FPS)
            uniform = np.stack([np.interp(grid, t, xy[:, k]) for k in range(2)], axis=1)
            return Trajectory(uniform, TOKEN_FPS)
        if "speed" in columns:
            return Trajectory.from_waypoints(xy, float(rows[0]["speed"]))  # from_waypoints bounds it
        raise UniactInputError(f"{path}: needs a 't' column (timestamps) or a 'speed' column (waypoints)")


def _points(value: Any, path: Path) -> np.ndarray:
    """A JSON list of [x, y] points as an array, its length checked before converting."""
    if not isinstance(value, list):
        raise UniactInputError(f"{path}: points must be a list of [x, y], got {type(value).__name__}")
    if len(value) > MAX_POINTS:
        raise UniactInputError(f"{path}: {len(value)} points; the limit is {MAX_POINTS}")
    return np.asarray(value, dtype=np.float64)
