"""Real motion formats in and out of UniAct (documented in ``docs/DATASET.md``, "Real formats").

Importers read a file of another tool and return a :class:`~uniact_core.motion.MotionClip` at
30 fps (the dataset rate), after checks that refuse a file rather than guess:

============  ==========================================================================
beyondmimic   BeyondMimic / mjlab motion ``.npz``: ``fps``, ``joint_pos [T,29]``,
              ``body_pos_w [T,B,3]``, ``body_quat_w [T,B,4]`` (wxyz); root = body 0 (or
              ``pelvis`` when ``body_names`` is stored); joints in ``joint_names`` order when
              stored, else G1 order, or Isaac Lab's with ``joint_order="isaaclab"``.
holosoma      holosoma ``.npz``: ``joint_pos [T,36]`` = root xyz, root quat wxyz, 29 joints
              in ``joint_names`` order (G1 order when absent); ``fps``.
lafan-csv     Unitree's LAFAN1-retargeted G1 CSV: no header, 36 columns = root xyz, root
              quat **xyzw**, 29 joints in G1 order; 30 fps unless ``--fps`` says otherwise.
generic       CSV with a header row, or ``.npz``, whose columns/keys are G1 joint names (the
              ``_joint`` suffix may be left off), optionally ``root_x..root_z`` and
              ``root_qw..root_qz`` (wxyz); fps from ``--fps`` or an ``fps`` column/key.
============  ==========================================================================

The exporter writes any clip as a BeyondMimic/mjlab motion ``.npz`` at 50 fps with the full
body state from our forward kinematics (velocities by finite differences), joints and bodies in
G1 order or, with ``joint_order="isaaclab"``, in the order Isaac Lab gives the G1 articulation
(what BeyondMimic's motion loader indexes into). A clip without a root (generated references)
gets :meth:`G1Kinematics.ground_root`.
"""

from __future__ import annotations

import csv
import json
import math
import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np
import typer

from uniact_core.atomic import save_npz, write_text_atomic
from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1
from uniact_core.rotations import continuous, quat_conj, quat_mul, quat_rotvec

FORMATS = ("beyondmimic", "holosoma", "lafan-csv", "generic")
#: "g1": our table's order (URDF / MuJoCo: left leg, right leg, waist, left arm, right arm);
#: "isaaclab": breadth-first over the tree, as Isaac Lab orders an articulation (RobotSpec.breadth_first_*).
JOINT_ORDERS = ("g1", "isaaclab")
IMPORT_FPS = 30.0
EXPORT_FPS = 50.0
LAFAN_FPS = 30.0

QUAT_TOLERANCE = 1e-2  # |‖q‖ − 1| above this is an error; below it q is renormalized
LIMIT_MARGIN = 0.5  # rad beyond a joint limit that is refused (wrong order or units)
ROOT_HEIGHT_MAX = 10.0  # m; a median pelvis height above this is centimetres or millimetres

ROOT_POS_COLUMNS = ("root_x", "root_y", "root_z")
ROOT_QUAT_COLUMNS = ("root_qw", "root_qx", "root_qy", "root_qz")


def resample(clip: MotionClip, fps: float) -> MotionClip:
    """:meth:`MotionClip.resample` (slerp for the root orientation)."""
    return clip.resample(fps)


# -- validation ----------------------------------------------------------------------------------


def _name_key(name: str) -> str:
    key = str(name).strip().lower()
    return key.removesuffix("_joint")


def g1_columns(names: Sequence[str], source: str) -> np.ndarray:
    """Index into ``names`` of each G1 joint (G1 order); names may lack the ``_joint`` suffix.

    Raises :class:`UniactInputError` naming every G1 joint that is missing.
    """
    keys: dict[str, int] = {}
    for i, name in enumerate(names):
        key = _name_key(name)
        if key in keys:
            raise UniactInputError(f"{source}: joint {name!r} appears twice")
        keys[key] = i
    wanted = g1().joint_names
    missing = [j for j in wanted if _name_key(j) not in keys]
    if missing:
        unknown = [str(n) for n in names if _name_key(n) not in {_name_key(j) for j in wanted}]
        hint = f"; unrecognised names: {', '.join(unknown)}" if unknown else ""
        raise UniactInputError(f"{source}: missing G1 joint(s) {', '.join(missing)}{hint}")
    return np.array([keys[_name_key(j)] for j in wanted])


def _first_bad_frame(array: np.ndarray) -> tuple[int, int]:
    bad = ~np.isfinite(array.reshape(len(array), -1))
    frame = int(np.argmax(bad.any(axis=1)))
    return frame, int(np.argmax(bad[frame]))


def validate(
    dof_pos: np.ndarray,
    root_pos: np.ndarray | None,
    root_quat: np.ndarray | None,
    source: str,
    limit_hint: str = "",
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    """Check imported arrays; return them as float64 with root quaternions renormalized.

    Refuses (never guesses): NaN/inf (frame index given), joint values that look like degrees
    (|q| > 2π, or one joint sweeping more than 2π), joints far outside the G1 limits, a root
    height that looks like centimetres, non-unit root quaternions. ``limit_hint`` is appended to
    the joint-limit error: the caller's guess at a likely mix-up.
    """
    spec = g1()
    dof_pos = np.asarray(dof_pos, dtype=np.float64)
    if dof_pos.ndim != 2 or dof_pos.shape[1] != spec.num_dof:
        raise UniactInputError(f"{source}: joint positions must be [T, {spec.num_dof}], got {list(dof_pos.shape)}")
    if len(dof_pos) == 0:
        raise UniactInputError(f"{source}: no frames")
    arrays = {"joint positions": dof_pos, "root position": root_pos, "root quaternion": root_quat}
    for what, array in arrays.items():
        if array is None:
            continue
        array = np.asarray(array, dtype=np.float64)
        if len(array) != len(dof_pos):
            raise UniactInputError(f"{source}: {what} has {len(array)} frames, joints have {len(dof_pos)}")
        if not np.isfinite(array).all():
            frame, column = _first_bad_frame(array)
            label = spec.joint_names[column] if what == "joint positions" else f"component {column}"
            raise UniactInputError(f"{source}: NaN or infinite {what} at frame {frame} ({label})")
    peak = np.abs(dof_pos).max(axis=0)
    sweep = dof_pos.max(axis=0) - dof_pos.min(axis=0)
    if (peak > 2 * math.pi).any() or (sweep > 2 * math.pi).any():
        j = int(np.argmax(np.maximum(peak, sweep)))
        raise UniactInputError(
            f"{source}: joint values look like degrees ({spec.joint_names[j]} reaches {peak[j]:.1f}, "
            f"sweeps {sweep[j]:.1f}; radians are needed): convert with numpy.deg2rad first"
        )
    below = spec.lower - LIMIT_MARGIN - dof_pos
    above = dof_pos - spec.upper - LIMIT_MARGIN
    excess = np.maximum(below, above)
    if (excess > 0).any():
        frame, j = np.unravel_index(int(np.argmax(excess)), excess.shape)
        raise UniactInputError(
            f"{source}: {spec.joint_names[j]} = {dof_pos[frame, j]:.3f} rad at frame {frame} is far outside its "
            f"limits [{spec.lower[j]:.2f}, {spec.upper[j]:.2f}]; wrong joint order or units?{limit_hint}"
        )
    if root_pos is not None:
        root_pos = np.asarray(root_pos, dtype=np.float64)
        if root_pos.ndim != 2 or root_pos.shape[1] != 3:
            raise UniactInputError(f"{source}: root position must be [T, 3], got {list(root_pos.shape)}")
        height = float(np.median(root_pos[:, 2]))
        if abs(height) > ROOT_HEIGHT_MAX:
            raise UniactInputError(
                f"{source}: root height {height:.1f} looks like centimetres or millimetres; metres are needed"
            )
    if root_quat is not None:
        root_quat = np.asarray(root_quat, dtype=np.float64)
        if root_quat.ndim != 2 or root_quat.shape[1] != 4:
            raise UniactInputError(f"{source}: root quaternion must be [T, 4], got {list(root_quat.shape)}")
        norm = np.linalg.norm(root_quat, axis=1)
        off = np.abs(norm - 1.0)
        if (off > QUAT_TOLERANCE).any():
            frame = int(np.argmax(off > QUAT_TOLERANCE))
            raise UniactInputError(
                f"{source}: root quaternion at frame {frame} is not unit (norm {norm[frame]:.4f}); "
                "expected a rotation quaternion"
            )
        root_quat = root_quat / norm[:, None]
    return dof_pos, root_pos, root_quat


def _fps(value: object, given: float | None, source: str) -> float:
    """The clip's rate: the file's ``value`` or ``given`` (``--fps``); they must agree if both."""
    stored = None
    if value is not None:
        array = np.asarray(value, dtype=np.float64).reshape(-1)
        if array.size == 0 or not np.isfinite(array).all() or not np.allclose(array, array[0]):
            raise UniactInputError(f"{source}: fps must be one number, got {array.tolist()[:5]}")
        stored = float(array[0])
    if stored is not None and given is not None and not math.isclose(stored, given, rel_tol=1e-6):
        raise UniactInputError(f"{source}: file says {stored:g} fps but --fps {given:g} was given")
    fps = stored if stored is not None else given
    if fps is None:
        raise UniactInputError(f"{source}: no fps in the file; pass --fps")
    if not fps > 0:
        raise UniactInputError(f"{source}: fps must be positive, got {fps:g}")
    return fps


def _clip(dof_pos, root_pos, root_quat, fps: float, source: Path, fmt: str, limit_hint: str = "", **meta) -> MotionClip:
    dof_pos, root_pos, root_quat = validate(dof_pos, root_pos, root_quat, str(source), limit_hint)
    clip = MotionClip(
        dof_pos=dof_pos,
        fps=fps,
        root_pos=root_pos,
        root_quat=root_quat,
        meta={"source": source.name, "format": fmt, "source_fps": fps, **meta},
    )
    return resample(clip, IMPORT_FPS)


def _load_npz(path: Path) -> dict[str, np.ndarray]:
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except (OSError, ValueError) as exc:
        raise UniactInputError(f"{path}: cannot read .npz ({exc})") from exc


def _require(data: Mapping[str, np.ndarray], keys: Sequence[str], path: Path, fmt: str) -> None:
    missing = [k for k in keys if k not in data]
    if missing:
        raise UniactInputError(f"{path}: not a {fmt} file, missing {', '.join(missing)} (has {', '.join(sorted(data))})")


def _names(array: np.ndarray) -> list[str]:
    return [str(n) for n in np.asarray(array).reshape(-1)]


# -- importers -----------------------------------------------------------------------------------


def ordered_names(joint_order: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(joint names, body names) of the G1 in ``joint_order`` (one of :data:`JOINT_ORDERS`)."""
    if joint_order not in JOINT_ORDERS:
        raise UniactInputError(f"unknown joint order {joint_order!r}; use one of {', '.join(JOINT_ORDERS)}")
    spec = g1()
    if joint_order == "isaaclab":
        return spec.breadth_first_joints, spec.breadth_first_bodies
    return spec.joint_names, spec.body_names


def read_beyondmimic(path: str | Path, fps: float | None = None, joint_order: str = "g1") -> MotionClip:
    """BeyondMimic / mjlab motion ``.npz`` → MotionClip at 30 fps. ``joint_order`` says how the
    columns of a file without ``joint_names`` are ordered (stored names always win)."""
    order_joints, _ = ordered_names(joint_order)
    path = Path(path)
    data = _load_npz(path)
    _require(data, ("joint_pos", "body_pos_w", "body_quat_w"), path, "BeyondMimic motion")
    rate = _fps(data.get("fps"), fps, str(path))
    joint_pos = np.asarray(data["joint_pos"], dtype=np.float64)
    if joint_pos.ndim != 2:
        raise UniactInputError(f"{path}: joint_pos must be [T, 29], got {list(joint_pos.shape)}")
    if "joint_names" in data:
        names = _names(data["joint_names"])
        if len(names) != joint_pos.shape[1]:
            raise UniactInputError(f"{path}: {len(names)} joint_names for {joint_pos.shape[1]} joint_pos columns")
        joint_pos = joint_pos[:, g1_columns(names, str(path))]
    elif joint_pos.shape[1] == len(order_joints):  # a wrong width is reported by validate()
        joint_pos = joint_pos[:, g1_columns(order_joints, str(path))]
    body_pos, body_quat = np.asarray(data["body_pos_w"]), np.asarray(data["body_quat_w"])
    if body_pos.ndim != 3 or body_pos.shape[2] != 3 or body_quat.ndim != 3 or body_quat.shape[2] != 4:
        raise UniactInputError(
            f"{path}: body_pos_w must be [T, B, 3] and body_quat_w [T, B, 4], got {list(body_pos.shape)}, {list(body_quat.shape)}"
        )
    root = 0  # the pelvis in G1 and Isaac Lab order alike
    if "body_names" in data:
        bodies = _names(data["body_names"])
        root = bodies.index("pelvis") if "pelvis" in bodies else 0
    hint = ""
    if "joint_names" not in data and joint_order == "g1":
        hint = " (files written by Isaac Lab tools store joints in its order: try --joint-order isaaclab)"
    return _clip(joint_pos, body_pos[:, root], body_quat[:, root], rate, path, "beyondmimic", limit_hint=hint)


def read_holosoma(path: str | Path, fps: float | None = None) -> MotionClip:
    """holosoma ``.npz`` (``joint_pos [T,36]`` = root xyz, wxyz, 29 joints) → MotionClip at 30 fps."""
    path = Path(path)
    data = _load_npz(path)
    _require(data, ("joint_pos",), path, "holosoma motion")
    rate = _fps(data.get("fps"), fps, str(path))
    qpos = np.asarray(data["joint_pos"], dtype=np.float64)
    if qpos.ndim != 2 or qpos.shape[1] != 7 + g1().num_dof:
        raise UniactInputError(f"{path}: holosoma joint_pos must be [T, 36] (root xyz, wxyz, 29 joints), got {list(qpos.shape)}")
    joints = qpos[:, 7:]
    if "joint_names" in data:
        names = _names(data["joint_names"])
        if len(names) != joints.shape[1]:
            raise UniactInputError(f"{path}: {len(names)} joint_names for {joints.shape[1]} joint columns")
        joints = joints[:, g1_columns(names, str(path))]
    return _clip(joints, qpos[:, 0:3], qpos[:, 3:7], rate, path, "holosoma")


def _read_csv(path: Path) -> list[list[str]]:
    try:
        with open(path, newline="") as handle:
            rows = [row for row in csv.reader(handle) if row and any(cell.strip() for cell in row)]
    except (OSError, UnicodeDecodeError) as exc:
        raise UniactInputError(f"{path}: cannot read CSV ({exc})") from exc
    if not rows:
        raise UniactInputError(f"{path}: empty CSV")
    return rows


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _floats(rows: list[list[str]], width: int, path: Path, first_line: int) -> np.ndarray:
    out = np.empty((len(rows), width))
    for i, row in enumerate(rows):
        if len(row) != width:
            raise UniactInputError(f"{path}: line {first_line + i} has {len(row)} columns, expected {width}")
        for j, cell in enumerate(row):
            cell = cell.strip()
            try:
                out[i, j] = float(cell) if cell else math.nan
            except ValueError:
                raise UniactInputError(f"{path}: line {first_line + i}, column {j + 1}: {cell!r} is not a number") from None
    return out


def read_lafan_csv(path: str | Path, fps: float | None = None) -> MotionClip:
    """Unitree LAFAN1-retargeted G1 CSV (no header; root xyz, quat xyzw, 29 joints) → 30 fps clip."""
    path = Path(path)
    rows = _read_csv(path)
    if not all(_is_number(c) for c in rows[0] if c.strip()):
        raise UniactInputError(f"{path}: LAFAN CSV has no header row; this one has ({rows[0][:3]}...): use --format generic")
    values = _floats(rows, 7 + g1().num_dof, path, 1)
    xyzw = values[:, 3:7]
    wxyz = xyzw[:, [3, 0, 1, 2]]
    return _clip(values[:, 7:], values[:, 0:3], wxyz, fps or LAFAN_FPS, path, "lafan-csv")


def _generic_columns(columns: Mapping[str, np.ndarray], fps: float | None, path: Path) -> MotionClip:
    keyed = {_name_key(k): k for k in columns}
    meta_keys = {"fps", "time", "t", "frame", "timestamp"}
    root_keys = set(ROOT_POS_COLUMNS + ROOT_QUAT_COLUMNS)
    joint_cols = [k for k in columns if _name_key(k) not in meta_keys | root_keys]
    order = g1_columns(joint_cols, str(path))
    known = {_name_key(j) for j in g1().joint_names}
    dof_pos = np.stack([np.asarray(columns[joint_cols[i]], dtype=np.float64).reshape(-1) for i in order], axis=1)

    def group(names: Sequence[str]) -> np.ndarray | None:
        present = [n for n in names if n in keyed]
        if not present:
            return None
        if len(present) != len(names):
            missing = [n for n in names if n not in keyed]
            raise UniactInputError(f"{path}: root columns incomplete, missing {', '.join(missing)}")
        return np.stack([np.asarray(columns[keyed[n]], dtype=np.float64).reshape(-1) for n in names], axis=1)

    rate_value = columns[keyed["fps"]] if "fps" in keyed else None
    if rate_value is None and fps is None:
        for tkey in ("time", "t", "timestamp"):
            if tkey in keyed and len(columns[keyed[tkey]]) > 1:
                dt = np.diff(np.asarray(columns[keyed[tkey]], dtype=np.float64))
                if np.isfinite(dt).all() and (dt > 0).all() and np.allclose(dt, dt.mean(), rtol=1e-3):
                    rate_value = np.array([round(1.0 / dt.mean(), 6)])
                break
    rate = _fps(rate_value, fps, str(path))
    ignored = [k for k in joint_cols if _name_key(k) not in known]
    return _clip(dof_pos, group(ROOT_POS_COLUMNS), group(ROOT_QUAT_COLUMNS), rate, path, "generic",
                 **({"ignored_columns": ignored} if ignored else {}))  # fmt: skip


def read_generic(path: str | Path, fps: float | None = None) -> MotionClip:
    """CSV with a joint-name header, or ``.npz`` keyed by joint names → MotionClip at 30 fps.

    An ``.npz`` may instead hold ``joint_names`` + ``joint_pos`` (or ``dof_pos``) ``[T, J]`` and
    ``root_pos [T,3]`` / ``root_quat [T,4]`` (wxyz). Columns that are no G1 joint, root, ``fps``
    or time column are ignored (listed in ``meta["ignored_columns"]``).
    """
    path = Path(path)
    columns: dict[str, np.ndarray] = {}
    if path.suffix.lower() == ".npz":
        data = _load_npz(path)
        matrix_key = next((k for k in ("joint_pos", "dof_pos") if k in data), None)
        if matrix_key is not None and "joint_names" in data:
            matrix = np.asarray(data[matrix_key], dtype=np.float64)
            names = _names(data["joint_names"])
            if matrix.ndim != 2 or matrix.shape[1] != len(names):
                raise UniactInputError(f"{path}: {matrix_key} {list(matrix.shape)} does not match {len(names)} joint_names")
            columns.update({n: matrix[:, i] for i, n in enumerate(names)})
            if "fps" in data:
                columns["fps"] = data["fps"]
        else:
            if matrix_key is not None:
                raise UniactInputError(f"{path}: {matrix_key} needs a joint_names array beside it (or use --format holosoma/beyondmimic)")
            skip = {"meta", "joint_names", "root_pos", "root_quat"}
            columns.update({k: v for k, v in data.items() if k not in skip})
        for key, cols in (("root_pos", ROOT_POS_COLUMNS), ("root_quat", ROOT_QUAT_COLUMNS)):
            if key in data:
                value = np.asarray(data[key], dtype=np.float64)
                if value.ndim != 2 or value.shape[1] != len(cols):
                    raise UniactInputError(f"{path}: {key} must be [T, {len(cols)}], got {list(value.shape)}")
                columns.update({c: value[:, i] for i, c in enumerate(cols)})
    else:
        rows = _read_csv(path)
        header = [c.strip() for c in rows[0]]
        if all(_is_number(c) for c in header if c):
            raise UniactInputError(f"{path}: generic CSV needs a header row of joint names (a headerless G1 CSV is --format lafan-csv)")
        values = _floats(rows[1:], len(header), path, 2)
        if len(values) == 0:
            raise UniactInputError(f"{path}: no frames after the header")
        columns.update({name: values[:, i] for i, name in enumerate(header)})
    fps_keys = [k for k in columns if _name_key(k) == "fps"]
    for key in fps_keys:  # an fps key is a scalar, an fps column a constant column
        columns[key] = np.asarray(columns[key]).reshape(-1)
    lengths = {k: len(np.asarray(v).reshape(-1)) for k, v in columns.items() if _name_key(k) != "fps"}
    if len(set(lengths.values())) > 1:
        raise UniactInputError(f"{path}: columns have different lengths {sorted(set(lengths.values()))}")
    return _generic_columns(columns, fps, path)


READERS: dict[str, Callable[..., MotionClip]] = {
    "beyondmimic": read_beyondmimic,
    "holosoma": read_holosoma,
    "lafan-csv": read_lafan_csv,
    "generic": read_generic,
}


def import_motion(path: str | Path, fmt: str, fps: float | None = None, joint_order: str = "g1") -> MotionClip:
    """Read ``path`` in format ``fmt`` (one of :data:`FORMATS`) as a MotionClip at 30 fps.

    ``fps`` is the source rate where the file has none (it must agree where it has one);
    ``joint_order`` (beyondmimic only) the column order of a file without ``joint_names``.
    """
    if fmt not in READERS:
        raise UniactInputError(f"unknown format {fmt!r}; use one of {', '.join(FORMATS)}")
    ordered_names(joint_order)  # refuses an unknown order
    if joint_order != "g1" and fmt != "beyondmimic":
        raise UniactInputError(f"--joint-order applies to --format beyondmimic; {fmt} files are read by their own rule")
    path = Path(path)
    if not path.is_file():
        raise UniactInputError(f"{path}: no such file")
    if fmt == "beyondmimic":
        return read_beyondmimic(path, fps=fps, joint_order=joint_order)
    return READERS[fmt](path, fps=fps)


# -- exporter ------------------------------------------------------------------------------------


def _angular_velocity(quat: np.ndarray, dt: float) -> np.ndarray:
    """World-frame angular velocity ``[T, B, 3]`` of orientations ``[T, B, 4]`` (wxyz), by
    central differences (one-sided at the ends)."""
    n = len(quat)
    if n < 2:
        return np.zeros(quat.shape[:-1] + (3,))
    nxt = np.concatenate([quat[1:], quat[-1:]])
    prv = np.concatenate([quat[:1], quat[:-1]])
    steps = np.full(n, 2.0)
    steps[0] = steps[-1] = 1.0
    return quat_rotvec(quat_mul(nxt, quat_conj(prv))) / (steps[:, None, None] * dt)


def beyondmimic_arrays(clip: MotionClip, fps: float = EXPORT_FPS, joint_order: str = "g1") -> dict[str, np.ndarray]:
    """The arrays of a BeyondMimic/mjlab motion file for ``clip``, resampled to ``fps``, joints
    and bodies in ``joint_order`` (:data:`JOINT_ORDERS`)."""
    from uniact_core.kinematics import G1Kinematics

    names, bodies = ordered_names(joint_order)
    clip = resample(clip, fps)
    spec = g1()
    kin = G1Kinematics(bodies)
    dof = clip.dof_pos.astype(np.float64)
    root_pos = None if clip.root_pos is None else clip.root_pos.astype(np.float64)
    root_quat = None if clip.root_quat is None else clip.root_quat.astype(np.float64)
    if root_pos is None:
        ground_pos, ground_quat = kin.ground_root(dof)
        root_pos = ground_pos
        root_quat = ground_quat if root_quat is None else root_quat
    elif root_quat is None:
        root_quat = np.tile([1.0, 0.0, 0.0, 0.0], (len(dof), 1))
    root_quat = continuous(root_quat)
    body_pos, body_quat = kin.forward(dof, root_pos, root_quat)
    dt = 1.0 / fps
    if len(dof) > 1:
        joint_vel = np.gradient(dof, dt, axis=0)
        body_lin_vel = np.gradient(body_pos, dt, axis=0)
    else:
        joint_vel, body_lin_vel = np.zeros_like(dof), np.zeros_like(body_pos)
    columns = np.array([spec.index(n) for n in names])
    return {
        "fps": np.array([int(fps) if float(fps).is_integer() else float(fps)]),
        "joint_pos": dof[:, columns].astype(np.float32),
        "joint_vel": joint_vel[:, columns].astype(np.float32),
        "body_pos_w": body_pos.astype(np.float32),
        "body_quat_w": body_quat.astype(np.float32),
        "body_lin_vel_w": body_lin_vel.astype(np.float32),
        "body_ang_vel_w": _angular_velocity(body_quat, dt).astype(np.float32),
        "joint_names": np.array(names),
        "body_names": np.array(kin.body_names),
    }


def export_beyondmimic(clip: MotionClip, path: str | Path, fps: float = EXPORT_FPS, joint_order: str = "g1") -> Path:
    """Write ``clip`` as a BeyondMimic/mjlab motion ``.npz`` (atomically)."""
    path = Path(path)
    save_npz(path, beyondmimic_arrays(clip, fps, joint_order))
    return path


# -- CLI -----------------------------------------------------------------------------------------

_EXTENSIONS = {"beyondmimic": (".npz",), "holosoma": (".npz",), "lafan-csv": (".csv",), "generic": (".csv", ".npz")}


def _sources(paths: Sequence[Path], fmt: str) -> list[Path]:
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            found = sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in _EXTENSIONS[fmt])
            if not found:
                raise UniactInputError(f"{path}: no {'/'.join(_EXTENSIONS[fmt])} files for --format {fmt}")
            files.extend(found)
        elif path.is_file():
            files.append(path)
        else:
            raise UniactInputError(f"{path}: no such file or directory")
    return files


def text_from_name(path: Path) -> str:
    """``walk_forward_02.csv`` → ``walk forward``: the clip's text in an imported dataset."""
    words = [w for w in re.split(r"[^A-Za-z]+", path.stem) if w]
    return " ".join(words).lower() or path.stem


def import_files(sources: Sequence[Path], fmt: str, out: Path, fps: float | None = None, seed: int = 0,
                 joint_order: str = "g1") -> Path:  # fmt: skip
    """Import ``sources`` into a UniAct dataset directory ``out`` (replaced atomically)."""
    from uniact_core.dataset.format import Sample, write_dataset

    files = _sources(sources, fmt)
    if not files:
        raise UniactInputError("no source files given")
    manifests: dict[Path, dict] = {}
    samples = []
    for path in files:
        clip = import_motion(path, fmt, fps, joint_order)
        if path.parent not in manifests:  # files from `uniact data export` keep their texts
            manifest = path.parent / "manifest.json"
            try:
                manifests[path.parent] = json.loads(manifest.read_text()).get("files", {}) if manifest.is_file() else {}
            except (OSError, ValueError, AttributeError):
                manifests[path.parent] = {}
        texts = manifests[path.parent].get(path.name, {}).get("texts") or [text_from_name(path)]
        labels = {"source": str(path), "format": fmt, "source_fps": clip.meta["source_fps"]}
        samples.append(Sample("text", group=path.stem, motion=clip, texts=list(texts), labels=labels))
    return write_dataset(out, samples, {"name": f"imported-{fmt}", "scale": "imported"}, seed=seed)


def export_paths(sources: Sequence[Path], fmt: str, out: Path, fps: float = EXPORT_FPS, joint_order: str = "g1") -> list[Path]:
    """Export MotionClip files and/or dataset directories to ``out``; returns the files written.

    A dataset exports every clip as ``<clip id>.npz`` plus ``manifest.json`` (id → texts,
    split, source); a clip file exports as ``<stem>.npz``.
    """
    if fmt != "beyondmimic":
        raise UniactInputError(f"unknown export format {fmt!r}; use beyondmimic")
    from uniact_core.dataset.format import Dataset

    written: list[Path] = []
    manifest: dict[str, dict] = {}
    for source in sources:
        if source.is_dir():
            dataset = Dataset(source)
            for record in dataset:
                target = out / f"{record.id}.npz"
                written.append(export_beyondmimic(dataset.motion(record), target, fps, joint_order))
                manifest[target.name] = {"dataset": str(source), "id": record.id, "modality": record.modality,
                                         "split": record.split, "texts": record.texts}  # fmt: skip
        elif source.is_file():
            target = out / f"{source.stem}.npz"
            written.append(export_beyondmimic(MotionClip.load(source), target, fps, joint_order))
            manifest[target.name] = {"clip": str(source)}
        else:
            raise UniactInputError(f"{source}: no such file or directory")
    if len({p.name for p in written}) != len(written):
        raise UniactInputError("two sources export to the same file name; export them to separate --out directories")
    write_text_atomic(out / "manifest.json", json.dumps({"format": fmt, "fps": fps, "joint_order": joint_order, "files": manifest}, indent=1, sort_keys=True))
    return written


def import_command(
    sources: list[Path] = typer.Argument(..., help="Source files (or directories of them)."),
    fmt: str = typer.Option(..., "--format", help="beyondmimic, holosoma, lafan-csv or generic."),
    out: Path = typer.Option(..., "--out", help="Dataset directory to write (replaced atomically)."),
    fps: float | None = typer.Option(None, "--fps", help="Source rate where the file stores none (lafan-csv: 30)."),
    seed: int = typer.Option(0, "--seed", help="Seed of the 80/20 train/test split."),
    joint_order: str = typer.Option("g1", "--joint-order", help="beyondmimic files without joint_names: g1 or isaaclab (Isaac Lab's articulation order)."),
) -> None:
    """Import real motion files into a UniAct dataset (30 fps, one text clip per file)."""
    path = import_files(sources, fmt, out, fps, seed, joint_order)
    from uniact_core.dataset.format import Dataset

    dataset = Dataset(path)
    seconds = sum(c.duration for c in dataset)
    typer.echo(f"imported {len(dataset)} clip(s), {seconds:.1f} s → {path}")


def export_command(
    sources: list[Path] = typer.Argument(..., help="A dataset directory or MotionClip .npz files."),
    fmt: str = typer.Option("beyondmimic", "--format", help="beyondmimic (BeyondMimic/mjlab motion .npz)."),
    out: Path = typer.Option(..., "--out", help="Directory for the exported files."),
    fps: float = typer.Option(EXPORT_FPS, "--fps", help="Output rate."),
    joint_order: str = typer.Option("g1", "--joint-order", help="g1, or isaaclab: joints and bodies in Isaac Lab's order (for BeyondMimic training)."),
) -> None:
    """Export motions as BeyondMimic/mjlab motion files with full body state from our FK."""
    written = export_paths(sources, fmt, out, fps, joint_order)
    typer.echo(f"exported {len(written)} motion(s) at {fps:g} fps → {out}")
