"""``uniact render`` (and ``generate/track --render``): the real G1 drawn by MuJoCo's offscreen renderer.

The scene is :func:`uniact_core.render_scene.render_model`: the physics model with the G1's STL
shell, a floor and a sun that casts shadows. On a machine without a GPU MuJoCo renders through Mesa
(EGL, or OSMesa with ``MUJOCO_GL=osmesa``); ``MUJOCO_GL`` defaults to ``egl`` here.

Where the robot stands: a clip's own root when it has one (tracked robots, trajectories); otherwise
the pelvis upright on the floor (:meth:`G1Kinematics.ground_root`), or, when a target path is
given, the root its stance feet imply (:func:`uniact_core.odometry.walked_root`), so a generated
walk really walks (``uniact generate --trajectory`` saves that root with the clip). The camera follows the pelvis and frames the whole body.

Floor overlays: the target path (orange; by default the one the clip records in
``meta["target_path"]``) and the path the pelvis has walked so far (blue).
Outputs: ``.mp4`` (H.264 through imageio-ffmpeg's bundled ffmpeg), ``.gif`` and ``.png`` (a strip
of frames spread over the clip). :func:`render_side_by_side` puts a reference and the tracked
robot next to each other, each panel followed by its own camera.
"""

from __future__ import annotations

import itertools
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactError, UniactInputError
from uniact_core.motion import MotionClip

CAMERAS = ("follow", "side", "front")
DEFAULT_SIZE = (640, 480)
#: Camera distance (m) at MuJoCo's default 45 deg vertical field of view: the frame is 2.0 m tall at
#: the robot, so the 1.3 m G1 fills about 65 % of its height.
CAMERA_DISTANCE = 2.4
LOOK_HEIGHT = 0.68  # a little above half the G1's height: raised hands stay in the frame
TARGET_RGBA = np.array([1.0, 0.55, 0.1, 1.0], dtype=np.float32)
WALKED_RGBA = np.array([0.15, 0.45, 0.95, 1.0], dtype=np.float32)


def parse_size(text: str) -> tuple[int, int]:
    """``"640x480"`` -> (640, 480); both even (H.264 with 4:2:0 colour needs even sides)."""
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise UniactInputError(f"--size must look like 640x480, got {text!r}") from None
    if not (16 <= width <= 4096 and 16 <= height <= 4096):
        raise UniactInputError(f"--size {text}: each side must be in 16..4096 pixels")
    return width - width % 2, height - height % 2


@dataclass
class _Placed:
    """A clip with a root for every frame (resampled to the render rate)."""

    dof_pos: np.ndarray
    root_pos: np.ndarray
    root_quat: np.ndarray


def _place(clip: MotionClip, target_path: np.ndarray | None) -> _Placed:
    if clip.root_pos is not None:
        quat = clip.root_quat if clip.root_quat is not None else np.tile([1.0, 0, 0, 0], (clip.num_frames, 1))
        return _Placed(clip.dof_pos, clip.root_pos.astype(np.float64), quat.astype(np.float64))
    if target_path is not None and len(target_path) > 1:
        from uniact_core.odometry import path_start, walked_root

        # Start where the path starts, facing its first move: the walk is then drawn over its target.
        start, yaw0 = path_start(target_path)
        root_pos, root_quat = walked_root(clip.dof_pos, start_xy=start, start_yaw=yaw0)
        return _Placed(clip.dof_pos, root_pos, root_quat)
    from uniact_core.kinematics import shared_kinematics

    root_pos, root_quat = shared_kinematics().ground_root(clip.dof_pos)
    return _Placed(clip.dof_pos, np.array(root_pos, dtype=np.float64), np.array(root_quat, dtype=np.float64))


def recorded_target(clip: MotionClip) -> np.ndarray | None:
    """The target path ``[K, 2]`` a clip records in ``meta["target_path"]`` (``uniact generate
    --trajectory`` writes it), so a render draws the walk beside what it was asked to walk."""
    value = clip.meta.get("target_path")
    if value is None:
        return None
    try:
        path = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        path = np.zeros((0, 0))
    if path.ndim != 2 or path.shape[1] != 2 or len(path) < 2 or not np.isfinite(path).all():
        raise UniactInputError("the clip's meta target_path must be a list of at least 2 finite [x, y] points")
    return path


def _yaw(quat: np.ndarray) -> float:
    w, x, y, z = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


class _Camera:
    """Follows the pelvis, smoothed so steps and sway do not shake the picture."""

    def __init__(self, mode: str, start_xy: np.ndarray, start_yaw: float):
        import mujoco

        if mode not in CAMERAS:
            raise UniactInputError(f"--camera must be one of {', '.join(CAMERAS)}, got {mode!r}")
        self.mode = mode
        self.cam = mujoco.MjvCamera()
        self.cam.distance, self.cam.elevation = CAMERA_DISTANCE, -10.0
        self.xy, self.yaw = np.array(start_xy, dtype=np.float64), start_yaw

    def update(self, xy: np.ndarray, yaw: float, smooth: float) -> mujoco.MjvCamera:  # noqa: F821
        self.xy += smooth * (np.asarray(xy) - self.xy)
        self.yaw += smooth * math.remainder(yaw - self.yaw, 2 * math.pi)
        # MuJoCo's azimuth is the direction the camera looks in; the robot faces +x at yaw 0.
        if self.mode == "side":
            azimuth = 90.0  # from the robot's right, fixed in the world
        elif self.mode == "front":
            azimuth = 180.0  # facing the robot's starting heading
        else:  # three-quarter front view that turns with the robot
            azimuth = math.degrees(self.yaw) + 180.0 - 30.0
        self.cam.azimuth = azimuth
        self.cam.lookat[:] = [self.xy[0], self.xy[1], LOOK_HEIGHT]
        return self.cam


def _add_segments(scene, points: np.ndarray, rgba: np.ndarray, width: float = 0.014, height: float = 0.004) -> None:
    import mujoco

    for a, b in itertools.pairwise(points):
        if scene.ngeom >= scene.maxgeom:
            return
        if np.linalg.norm(b[:2] - a[:2]) < 1e-4:
            continue
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3), np.eye(3).ravel(), rgba)
        mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, width,
                             np.array([a[0], a[1], height]), np.array([b[0], b[1], height]))  # fmt: skip
        scene.ngeom += 1


def render_frames(
    clip: MotionClip,
    fps: float = 15.0,
    size: tuple[int, int] = DEFAULT_SIZE,
    camera: str = "follow",
    target_path: np.ndarray | None = None,
    picks: np.ndarray | None = None,
) -> list[np.ndarray]:
    """RGB frames ``[H, W, 3]`` of ``clip`` at ``fps`` (or only the frame indices ``picks`` of the
    resampled clip). ``target_path`` ``[K, 2|3]`` is drawn on the floor."""
    import mujoco

    from uniact_core.g1_model import JOINT_QPOS
    from uniact_core.odometry import thin_path
    from uniact_core.render_scene import render_model, scene_option

    clip = clip.resample(fps)
    if target_path is None:
        target_path = recorded_target(clip)
    target = None if target_path is None else np.asarray(target_path, dtype=np.float64)
    placed = _place(clip, target)
    model = render_model()
    width, height = size
    model.vis.global_.offwidth, model.vis.global_.offheight = max(width, 640), max(height, 480)
    data = mujoco.MjData(model)
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as exc:  # no GL context: say how to get one
        raise UniactError(
            f"MuJoCo cannot render here ({exc}); install Mesa (Debian: libegl1 libgl1 or libosmesa6) "
            "and set MUJOCO_GL=egl or osmesa"
        ) from exc
    option = scene_option()
    frames = range(clip.num_frames) if picks is None else [int(i) for i in picks]
    view = _Camera(camera, placed.root_pos[frames[0], :2], _yaw(placed.root_quat[frames[0]]))
    smooth = 1.0 if picks is not None else min(1.0, 3.0 / fps)  # ~1/3 s lag in a video; none in stills
    target_line = None if target is None else thin_path(target)
    images = []
    try:
        for t in frames:
            data.qpos[:3] = placed.root_pos[t]
            data.qpos[3:7] = placed.root_quat[t]
            data.qpos[JOINT_QPOS] = placed.dof_pos[t]
            mujoco.mj_forward(model, data)
            cam = view.update(placed.root_pos[t, :2], _yaw(placed.root_quat[t]), smooth)
            renderer.update_scene(data, cam, option)
            if target_line is not None:
                _add_segments(renderer.scene, target_line, TARGET_RGBA)
            walked = placed.root_pos[: t + 1]
            if np.ptp(placed.root_pos[:, :2], axis=0).max() > 0.05 and len(walked) > 1:
                _add_segments(renderer.scene, thin_path(walked), WALKED_RGBA, width=0.016, height=0.008)
            images.append(renderer.render().copy())
    finally:
        renderer.close()
    return images


def _label(image: np.ndarray, text: str) -> np.ndarray:
    from PIL import Image, ImageDraw

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture)
    draw.rectangle([0, 0, 8 + 7 * len(text), 20], fill=(30, 30, 30))
    draw.text((5, 4), text, fill=(255, 255, 255))
    return np.asarray(picture)


def _write(images: list[np.ndarray], out: Path, fps: float, strip: bool) -> Path:
    from PIL import Image

    from uniact_core.atomic import atomic_path

    suffix = out.suffix.lower()
    with atomic_path(out) as tmp:
        if suffix == ".png":
            Image.fromarray(np.concatenate(images, axis=1) if strip else images[0]).save(tmp, format="PNG")
        elif suffix == ".gif":
            frames = [Image.fromarray(i) for i in images]
            frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0)
        else:
            import imageio_ffmpeg

            height, width = images[0].shape[:2]
            # imageio-ffmpeg's own ffmpeg binary; yuv420p so every player opens it.
            writer = imageio_ffmpeg.write_frames(str(tmp), (width, height), fps=fps, codec="libx264",
                                                 pix_fmt_out="yuv420p", quality=7, macro_block_size=1,
                                                 output_params=["-f", "mp4"])  # fmt: skip
            writer.send(None)
            for image in images:
                writer.send(np.ascontiguousarray(image))
            writer.close()
    return out


def _check_out(out: str | os.PathLike) -> Path:
    from uniact_core.atomic import check_output

    out = Path(out)
    if out.suffix.lower() not in (".mp4", ".gif", ".png"):
        raise UniactInputError(f"{out}: render to .mp4, .gif or .png")
    return check_output(out)


MAX_RENDER_FPS = 120.0  # beyond any video player
MAX_RENDER_BYTES = 2**30  # the frames of a video are held in memory until written: at most 1 GiB of them


def _check_rate(clip: MotionClip, fps: float, size: tuple[int, int], panels: int = 1) -> float:
    """Refuse, before rendering, a rate or a length whose frames would not fit the memory budget
    (``render --fps 1e9`` grew to 22.7 GB before being killed)."""
    from uniact_core import limits

    fps = limits.number(fps, "--fps", 1.0, MAX_RENDER_FPS)
    frames = limits.resampled_frames(clip.duration, fps, "the clip")
    need = frames * size[0] * size[1] * 3 * panels
    if need > MAX_RENDER_BYTES:
        raise UniactInputError(
            f"{frames} frames of {size[0]}x{size[1]} ({clip.duration:.1f} s at {fps:g} fps) need {need / 2**30:.1f} GiB; "
            f"the limit is {MAX_RENDER_BYTES / 2**30:.0f} GiB: lower --fps or --size, or render a .png"
        )
    return fps


MAX_STRIP = 64  # frames side by side in one .png strip (64 of 640 px: 40,960 px wide)


def _check_strip(strip: int, size: tuple[int, int]) -> int:
    """A whole number of frames in [1, MAX_STRIP] whose strip fits the memory budget: the strip is
    one picture held in memory (``--strip 1000000`` grew without bound, ``--strip 0`` was taken for 1)."""
    if isinstance(strip, bool) or not isinstance(strip, int) or not 1 <= strip <= MAX_STRIP:
        raise UniactInputError(f"--strip must be a whole number of frames in [1, {MAX_STRIP}], got {strip!r}")
    need = strip * size[0] * size[1] * 3
    if need > MAX_RENDER_BYTES:
        raise UniactInputError(f"--strip {strip} of {size[0]}x{size[1]} needs {need / 2**30:.1f} GiB; the limit is "
                               f"{MAX_RENDER_BYTES / 2**30:.0f} GiB: fewer frames or a smaller --size")  # fmt: skip
    return strip


def render_clip(
    clip: MotionClip,
    out: str | os.PathLike,
    fps: float = 15.0,
    size: tuple[int, int] = DEFAULT_SIZE,
    camera: str = "follow",
    target_path: np.ndarray | None = None,
    strip: int = 5,
) -> Path:
    """Write ``.mp4``, ``.gif`` or ``.png`` (a strip of ``strip`` frames spread over the clip; 1: one
    frame from the middle)."""
    out = _check_out(out)
    strip = _check_strip(strip, size)
    fps = _check_rate(clip, fps, size if out.suffix.lower() != ".png" else (1, 1))  # a .png renders a few frames only
    picks = None
    if out.suffix.lower() == ".png":
        n = clip.resample(fps).num_frames
        picks = np.array([n // 2]) if strip <= 1 else np.linspace(0, n - 1, strip).round().astype(int)
    images = render_frames(clip, fps, size, camera, target_path, picks)
    return _write(images, out, fps, strip > 1)


def render_side_by_side(
    reference: MotionClip,
    tracked: MotionClip,
    out: str | os.PathLike,
    fps: float = 15.0,
    size: tuple[int, int] = DEFAULT_SIZE,
    camera: str = "follow",
    target_path: np.ndarray | None = None,
    labels: tuple[str, str] = ("reference", "tracked"),
) -> Path:
    """Reference (left) and tracked robot (right), each panel ``size``, same camera mode. When the
    tracked run ended early (a fall stops it), its panel holds the last pose while the reference
    plays on. A ``.png`` is the middle frame of the tracked run."""
    out = _check_out(out)
    fps = _check_rate(reference, fps, size if out.suffix.lower() != ".png" else (1, 1), panels=2)
    if target_path is None:
        target_path = recorded_target(reference)  # the tracked panel is judged against the same path
    n_ref, n_tracked = reference.resample(fps).num_frames, tracked.resample(fps).num_frames
    picks = np.arange(n_ref)
    if out.suffix.lower() == ".png":
        picks = np.array([min(n_ref, n_tracked) // 2])
    left = render_frames(reference, fps, size, camera, target_path, picks)
    right = render_frames(tracked, fps, size, camera, target_path, np.minimum(picks, n_tracked - 1))
    images = [np.concatenate([_label(a, labels[0]), _label(b, labels[1])], axis=1) for a, b in zip(left, right)]
    return _write(images, out, fps, strip=False)


def trajectory_points(path: str | os.PathLike) -> np.ndarray:
    """Positions ``[N, 2]`` of a trajectory file, read by the plugin of the modality whose inputs
    are paths to walk (its own loader and ``target_path``)."""
    from uniact_core.plugins import get_registry

    modality = get_registry().path_modality()
    return np.asarray(modality.target_path(modality.load(path)), dtype=np.float64)[:, :2]
