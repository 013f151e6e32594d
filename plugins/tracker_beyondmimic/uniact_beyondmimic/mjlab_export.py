"""A UniAct dataset as an mjlab training corpus, and the command that trains mjlab's G1 tracking
task on it with UniAct's 151-D student observation (docs/TRACKERS.md, "Scale-out").

mjlab (``mjlab`` 1.6.0 on PyPI: Isaac Lab's manager API on MuJoCo Warp) trains BeyondMimic's
tracking task from a motion ``.npz`` whose frames advance one per 50 Hz control step:
``fps``, ``joint_pos``/``joint_vel [T, 29]`` in its G1's joint order, and ``body_pos_w [T, 30, 3]``,
``body_quat_w [T, 30, 4]`` (wxyz), ``body_lin_vel_w``, ``body_ang_vel_w [T, 30, 3]`` (world frame)
for every body of its G1 in model order (its ``csv_to_npz`` script fills them by replaying the
motion in the simulator). :func:`export_corpus` writes the same arrays from the core's FK
(:func:`uniact_core.dataset.formats.beyondmimic_arrays`: 50 fps, velocities by finite
differences), reordered by name into mjlab's orders, one file per clip and all clips joined in
``corpus.npz`` (with ``clip_starts``), which the task module ``uniact_mjlab.py`` (copied beside
them; it runs in mjlab's own environment, never in UniAct's) trains on without crossing a seam.

mjlab's exported ``policy.onnx`` loads back through :class:`uniact_beyondmimic.onnx_policy.OnnxPolicy`
(``uniact track REF --tracker beyondmimic --policy policy.onnx``).
"""

from __future__ import annotations

import json
import shlex
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip

MJLAB_VERSION = "1.6.0"
#: mjlab's task id for UniAct's observation (registered by ``uniact_mjlab.py``).
TASK_ID = "Uniact-Tracking-Flat-G1"
#: its experiment name: runs go to ``logs/rsl_rl/<EXPERIMENT>/<run>/`` (checkpoints, ``<run>.onnx``).
EXPERIMENT = "uniact_g1_tracking"
#: mjlab's control rate (decimation 4 × 5 ms); its motion command steps one frame per control step.
FPS = 50.0
TASK_FILE = "uniact_mjlab.py"
#: joint order of mjlab 1.6.0's G1 (``asset_zoo/robots/unitree_g1/xmls/g1.xml``, depth first).
MJLAB_G1_JOINTS: tuple[str, ...] = (
    "left_hip_pitch_joint", "left_hip_roll_joint", "left_hip_yaw_joint", "left_knee_joint",
    "left_ankle_pitch_joint", "left_ankle_roll_joint",
    "right_hip_pitch_joint", "right_hip_roll_joint", "right_hip_yaw_joint", "right_knee_joint",
    "right_ankle_pitch_joint", "right_ankle_roll_joint",
    "waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint",
    "left_shoulder_pitch_joint", "left_shoulder_roll_joint", "left_shoulder_yaw_joint", "left_elbow_joint",
    "left_wrist_roll_joint", "left_wrist_pitch_joint", "left_wrist_yaw_joint",
    "right_shoulder_pitch_joint", "right_shoulder_roll_joint", "right_shoulder_yaw_joint", "right_elbow_joint",
    "right_wrist_roll_joint", "right_wrist_pitch_joint", "right_wrist_yaw_joint",
)  # fmt: skip
#: body order of the same model (the world body excluded), pelvis first.
MJLAB_G1_BODIES: tuple[str, ...] = (
    "pelvis",
    "left_hip_pitch_link", "left_hip_roll_link", "left_hip_yaw_link", "left_knee_link",
    "left_ankle_pitch_link", "left_ankle_roll_link",
    "right_hip_pitch_link", "right_hip_roll_link", "right_hip_yaw_link", "right_knee_link",
    "right_ankle_pitch_link", "right_ankle_roll_link",
    "waist_yaw_link", "waist_roll_link", "torso_link",
    "left_shoulder_pitch_link", "left_shoulder_roll_link", "left_shoulder_yaw_link", "left_elbow_link",
    "left_wrist_roll_link", "left_wrist_pitch_link", "left_wrist_yaw_link",
    "right_shoulder_pitch_link", "right_shoulder_roll_link", "right_shoulder_yaw_link", "right_elbow_link",
    "right_wrist_roll_link", "right_wrist_pitch_link", "right_wrist_yaw_link",
)  # fmt: skip
MOTION_KEYS = ("joint_pos", "joint_vel", "body_pos_w", "body_quat_w", "body_lin_vel_w", "body_ang_vel_w")
ROOTLESS = ("ground", "odometry")


def task_source() -> Path:
    """``uniact_mjlab.py``, the mjlab task module (in the plugin's ``mjlab/`` folder of a checkout)."""
    path = Path(__file__).resolve().parent.parent / "mjlab" / TASK_FILE
    if not path.is_file():
        raise UniactInputError(f"{path}: the mjlab task module is missing (it ships in the source checkout)")
    return path


def with_root(clip: MotionClip, rootless: str = "ground") -> MotionClip:
    """``clip`` with a root: its own; else (``rootless="odometry"``) the root its stance feet imply
    (:func:`uniact_core.odometry.kinematic_root`, pelvis upright), or none (``"ground"``: the
    exporter stands it upright on the floor at the origin, :meth:`G1Kinematics.ground_root`)."""
    if rootless not in ROOTLESS:
        raise UniactInputError(f"rootless {rootless!r}: one of {', '.join(ROOTLESS)}")
    if clip.root_pos is not None or rootless == "ground":
        return clip
    from uniact_core.odometry import kinematic_root
    from uniact_core.rotations import yaw_quat

    root_pos, yaw = kinematic_root(clip.dof_pos)
    return MotionClip(clip.dof_pos, clip.fps, root_pos=root_pos, root_quat=yaw_quat(yaw), meta=dict(clip.meta))


def mjlab_arrays(clip: MotionClip, rootless: str = "ground") -> dict[str, np.ndarray]:
    """The arrays of an mjlab motion file for ``clip``: 50 fps, joints in :data:`MJLAB_G1_JOINTS`
    order, bodies in :data:`MJLAB_G1_BODIES` order (body poses by the core's FK)."""
    from uniact_core.dataset.formats import beyondmimic_arrays

    arrays = beyondmimic_arrays(with_root(clip, rootless), FPS, "g1")
    joints = [str(n) for n in arrays["joint_names"]]
    bodies = [str(n) for n in arrays["body_names"]]
    if sorted(joints) != sorted(MJLAB_G1_JOINTS) or sorted(bodies) != sorted(MJLAB_G1_BODIES):
        raise UniactInputError("the core's G1 does not have mjlab's joints and bodies")
    jcol = np.array([joints.index(n) for n in MJLAB_G1_JOINTS])
    bcol = np.array([bodies.index(n) for n in MJLAB_G1_BODIES])
    out: dict[str, np.ndarray] = {"fps": np.array([FPS])}
    for key in MOTION_KEYS:
        out[key] = np.ascontiguousarray(arrays[key][:, jcol if key.startswith("joint") else bcol], dtype=np.float32)
    out["joint_names"] = np.array(MJLAB_G1_JOINTS)
    out["body_names"] = np.array(MJLAB_G1_BODIES)
    return out


@dataclass
class ExportSummary:
    out: Path
    clips: list[dict] = field(default_factory=list)
    frames: int = 0

    @property
    def seconds(self) -> float:
        return self.frames / FPS


def export_corpus(datasets: list[Path], out: Path, split: str = "train", rootless: str = "ground",
                  skip_sources: tuple[str, ...] = (), modalities: tuple[str, ...] = (), envs: int = 4096,
                  iterations: int = 30000) -> ExportSummary:  # fmt: skip
    """Write every clip with motion of ``datasets`` (``split``: train, test, eval or all) as
    ``out/motions/<dataset>/<clip id>.npz``, all of them joined in ``out/corpus.npz`` (plus
    ``clip_starts``, ``clip_lengths``, ``clip_names``), ``out/manifest.json``, the task module
    ``out/uniact_mjlab.py`` and ``out/train.sh`` (:func:`train_command` with ``envs`` and
    ``iterations``). ``out`` is replaced whole (atomically)."""
    from uniact_core.atomic import atomic_dir, save_npz
    from uniact_core.dataset.format import Dataset

    if split not in ("train", "test", "eval", "all"):
        raise UniactInputError(f"--split {split!r}: train, test, eval or all")
    sets = [Dataset(d) for d in datasets]
    names = [d.root.resolve().name for d in sets]
    if len(set(names)) != len(names):
        raise UniactInputError(f"two datasets share a folder name ({', '.join(names)}); their files would collide")
    source = task_source()
    summary = ExportSummary(out=Path(out))
    corpus: dict[str, list[np.ndarray]] = {k: [] for k in MOTION_KEYS}
    with atomic_dir(out) as tmp:
        for dataset, name in zip(sets, names):
            for record in dataset.select(split=None if split == "all" else split):
                if record.motion is None or (modalities and record.modality not in modalities):
                    continue
                if skip_sources and str(record.labels.get("source", "")).startswith(skip_sources):
                    continue
                clip = dataset.motion(record)
                arrays = mjlab_arrays(clip, rootless)
                rel = f"motions/{name}/{record.id}.npz"
                save_npz(tmp / rel, arrays)
                frames = len(arrays["joint_pos"])
                summary.clips.append({"file": rel, "dataset": str(dataset.root), "id": record.id, "modality": record.modality,
                                      "split": record.split, "frames": frames, "start": summary.frames,
                                      "root": "own" if clip.root_pos is not None else rootless})  # fmt: skip
                summary.frames += frames
                for key in MOTION_KEYS:
                    corpus[key].append(arrays[key])
        if not summary.clips:
            raise UniactInputError(f"no clips with motion in split {split!r} of {', '.join(map(str, datasets))}")
        joined = {"fps": np.array([FPS]), **{k: np.concatenate(v) for k, v in corpus.items()},
                  "joint_names": np.array(MJLAB_G1_JOINTS), "body_names": np.array(MJLAB_G1_BODIES),
                  "clip_starts": np.array([c["start"] for c in summary.clips], dtype=np.int64),
                  "clip_lengths": np.array([c["frames"] for c in summary.clips], dtype=np.int64),
                  "clip_names": np.array([c["file"] for c in summary.clips])}  # fmt: skip
        save_npz(tmp / "corpus.npz", joined)
        shutil.copyfile(source, tmp / TASK_FILE)
        manifest = {"format": "mjlab-motion", "mjlab": MJLAB_VERSION, "fps": FPS, "split": split, "rootless": rootless,
                    "datasets": [{"path": str(d.root), **d.provenance()} for d in sets],
                    "frames": summary.frames, "seconds": round(summary.seconds, 2), "task": TASK_ID,
                    "joint_names": list(MJLAB_G1_JOINTS), "body_names": list(MJLAB_G1_BODIES), "clips": summary.clips}  # fmt: skip
        (tmp / "manifest.json").write_text(json.dumps(manifest, indent=1))
        args = shlex.join(train_command(Path("."), envs=envs, iterations=iterations)[1:])
        (tmp / "train.sh").write_text(
            "#!/bin/sh\n# mjlab's G1 tracking task with UniAct's observation, in mjlab's environment on a CUDA machine.\n"
            "# PYTHON: mjlab's python (default python); extra arguments go to mjlab's train.\n"
            f'cd "$(dirname "$0")" && exec "${{PYTHON:-python}}" {args} "$@"\n'
        )
        (tmp / "train.sh").chmod(0o755)
    return summary


def train_command(corpus_dir: Path, python: str = "python", envs: int = 4096, iterations: int = 30000,
                  device: str = "0") -> list[str]:  # fmt: skip
    """mjlab's training command for an exported corpus (``gpu_ids`` ``device``; ``cpu`` runs on the CPU)."""
    command = [python, str(corpus_dir / TASK_FILE), "train", "--motion", str(corpus_dir / "corpus.npz"),
               "--env.scene.num-envs", str(envs), "--agent.max-iterations", str(iterations)]  # fmt: skip
    if device == "cpu":
        command += ["--gpu-ids", "None"]
    else:
        command += ["--gpu-ids", device]
    return command


def dry_run_command(corpus_dir: Path, python: str = "python", build: bool = False, iterations: int = 0) -> list[str]:
    """The task module's dry run: builds the env config (``build``: also the environment on the
    CPU; ``iterations``: also trains that many PPO iterations on the CPU)."""
    command = [python, str(corpus_dir / TASK_FILE), "dry-run", "--motion", str(corpus_dir / "corpus.npz")]
    if build:
        command.append("--build")
    if iterations:
        command += ["--iterations", str(iterations)]
    return command
