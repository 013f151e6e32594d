"""``MotionClip``: the one container for robot motion, used by every tokenizer, tracker and tool."""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core import limits
from uniact_core.atomic import save_npz
from uniact_core.errors import UniactInputError
from uniact_core.robot import g1
from uniact_core.rotations import slerp_resample


@dataclass
class MotionClip:
    """Joint-space motion of the G1.

    ``dof_pos`` is ``[N, 29]`` in radians, in :func:`uniact_core.robot.g1` joint order.
    ``root_pos`` ``[N, 3]`` (m, world) and ``root_quat`` ``[N, 4]`` (wxyz) are optional:
    generated references carry no root, trajectories and tracked robots do.
    """

    dof_pos: np.ndarray
    fps: float
    root_pos: np.ndarray | None = None
    root_quat: np.ndarray | None = None
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.dof_pos = np.asarray(self.dof_pos, dtype=np.float32)
        num_dof = g1().num_dof
        if self.dof_pos.ndim != 2 or self.dof_pos.shape[1] != num_dof:
            raise UniactInputError(f"dof_pos must have shape [N, {num_dof}], got {list(self.dof_pos.shape)}")
        if len(self.dof_pos) == 0:
            raise UniactInputError("motion clip is empty (0 frames)")
        if not np.isfinite(self.dof_pos).all():
            raise UniactInputError("dof_pos contains NaN or infinite values")
        # Bounded, not just positive: every consumer resamples (to 50 Hz, to a render rate), and a
        # clip at 1e-3 fps would become millions of frames.
        self.fps = limits.fps(self.fps, "motion fps")
        for name, width in (("root_pos", 3), ("root_quat", 4)):
            value = getattr(self, name)
            if value is None:
                continue
            value = np.asarray(value, dtype=np.float32)
            if value.shape != (len(self.dof_pos), width):
                raise UniactInputError(f"{name} must have shape [{len(self.dof_pos)}, {width}], got {list(value.shape)}")
            if not np.isfinite(value).all():
                raise UniactInputError(f"{name} contains NaN or infinite values")
            setattr(self, name, value)

    @property
    def num_frames(self) -> int:
        return len(self.dof_pos)

    @property
    def duration(self) -> float:
        return self.num_frames / self.fps

    def dof_vel(self) -> np.ndarray:
        """Joint velocities (rad/s) by finite differences, same length as ``dof_pos``."""
        if self.num_frames < 2:
            return np.zeros_like(self.dof_pos)
        return np.gradient(self.dof_pos, 1.0 / self.fps, axis=0).astype(np.float32)

    def resample(self, fps: float) -> MotionClip:
        """Linear resampling of joints and root position; root orientation by slerp (a nearest-frame
        orientation makes a 30 fps clip's yaw rate jump at 50 Hz)."""
        if fps == self.fps:
            return self
        fps = limits.number(fps, "fps", 0.0, limits.MAX_FPS, low_open=True)
        src_t = np.arange(self.num_frames) / self.fps
        n_out = limits.resampled_frames(self.duration, fps)  # before allocating them
        dst_t = np.minimum(np.arange(n_out) / fps, src_t[-1])
        interp = lambda x: np.stack([np.interp(dst_t, src_t, x[:, j]) for j in range(x.shape[1])], axis=1)
        return MotionClip(
            dof_pos=interp(self.dof_pos),
            fps=fps,
            root_pos=None if self.root_pos is None else interp(self.root_pos),
            root_quat=None if self.root_quat is None else slerp_resample(self.root_quat, self.fps, dst_t).astype(self.root_quat.dtype),
            meta=dict(self.meta),
        )

    def save(self, path: str | os.PathLike) -> None:
        arrays: dict[str, Any] = {
            "dof_pos": self.dof_pos,
            "fps": np.float64(self.fps),
            "meta": np.array(json.dumps(self.meta, sort_keys=True)),
        }
        if self.root_pos is not None:
            arrays["root_pos"] = self.root_pos
        if self.root_quat is not None:
            arrays["root_quat"] = self.root_quat
        save_npz(path, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike) -> MotionClip:
        path = Path(path)
        if not path.is_file():
            raise UniactInputError(f"{path}: no such motion file" + (" (it is a directory)" if path.is_dir() else ""))
        try:
            loaded = np.load(path, allow_pickle=False)
            if not isinstance(loaded, np.lib.npyio.NpzFile):  # a bare .npy array: no fps, no joint order
                raise UniactInputError(f"{path}: a .npy array, not a MotionClip .npz (dof_pos + fps)")
            with loaded as data:
                missing = {"dof_pos", "fps"} - set(data.files)
                if missing:
                    raise UniactInputError(f"{path}: not a MotionClip file, missing {sorted(missing)}")
                _check_member_sizes(data, path)
                fps = data["fps"]
                if fps.shape != () or fps.dtype.kind not in "iuf":
                    raise UniactInputError(f"{path}: fps must be one number, got an array of shape {list(fps.shape)} ({fps.dtype})")
                meta = limits.loads_json(str(data["meta"]), f"{path} meta") if "meta" in data.files else {}
                if not isinstance(meta, dict):
                    raise UniactInputError(f"{path}: meta must be a JSON object, got {type(meta).__name__}")
                return cls(
                    dof_pos=data["dof_pos"],
                    fps=float(fps),
                    root_pos=data["root_pos"] if "root_pos" in data.files else None,
                    root_quat=data["root_quat"] if "root_quat" in data.files else None,
                    meta=meta,
                )
        except (OSError, ValueError, TypeError, EOFError, KeyError, zipfile.BadZipFile) as exc:
            if isinstance(exc, UniactInputError):
                raise
            raise UniactInputError(f"{path}: cannot read motion file ({exc})") from exc


MAX_MEMBER_BYTES = 512 * 2**20  # one array of a motion file, decompressed (2M frames of 29 float32 is 232 MB)


def _check_member_sizes(data: np.lib.npyio.NpzFile, path: Path) -> None:
    """Read every member's ``.npy`` header, not its data: a compressed .npz of 2 MB can hold
    gigabytes of zeros, and loading it would allocate them before any check could run."""
    for name in data.files:
        with data.zip.open(f"{name}.npy") as handle:
            version = np.lib.format.read_magic(handle)
            read = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
            shape, _, dtype = read(handle)
        size = int(np.prod(shape, dtype=np.float64)) * dtype.itemsize
        if size > MAX_MEMBER_BYTES:
            raise UniactInputError(f"{path}: {name} holds {size / 2**20:,.0f} MiB ({list(shape)}); the limit is {MAX_MEMBER_BYTES // 2**20} MiB")
