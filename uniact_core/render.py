"""``uniact render``: a MotionClip drawn by MuJoCo's offscreen renderer.

On a machine without a GPU MuJoCo renders through Mesa (EGL, or OSMesa with
``MUJOCO_GL=osmesa``); ``MUJOCO_GL`` defaults to ``egl`` here. Clips without a root are placed
on the floor with :meth:`G1Kinematics.ground_root`; a root path, when present, is drawn as a
line of markers on the floor.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactError, UniactInputError
from uniact_core.motion import MotionClip


def _frames(clip: MotionClip, fps: float, width: int, height: int, path: np.ndarray | None = None) -> list[np.ndarray]:
    import mujoco

    from uniact_core.g1_model import JOINT_QPOS, build_model
    from uniact_core.kinematics import G1Kinematics

    clip = clip.resample(fps)
    model = build_model(scene=True)
    data = mujoco.MjData(model)
    if clip.root_pos is None:
        root_pos, root_quat = G1Kinematics(model=build_model(scene=False)).ground_root(clip.dof_pos)
    else:
        root_pos, root_quat = clip.root_pos, clip.root_quat if clip.root_quat is not None else np.tile([1.0, 0, 0, 0], (clip.num_frames, 1))
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as exc:  # no GL context: say how to get one
        raise UniactError(
            f"MuJoCo cannot render here ({exc}); install Mesa (Debian: libegl1 libgl1 or libosmesa6) "
            "and set MUJOCO_GL=egl or osmesa"
        ) from exc
    camera = mujoco.MjvCamera()
    camera.distance, camera.elevation, camera.azimuth = 2.4, -12.0, 150.0
    if path is None and clip.root_pos is not None:
        path = clip.root_pos[:: max(1, int(round(clip.fps / 5)))]
    images = []
    for t in range(clip.num_frames):
        data.qpos[:3] = root_pos[t]
        data.qpos[3:7] = root_quat[t]
        data.qpos[JOINT_QPOS] = clip.dof_pos[t]
        mujoco.mj_forward(model, data)
        camera.lookat[:] = [root_pos[t][0], root_pos[t][1], 0.7]
        renderer.update_scene(data, camera)
        if path is not None:
            scene = renderer.scene
            for point in path:
                if scene.ngeom >= scene.maxgeom:
                    break
                mujoco.mjv_initGeom(
                    scene.geoms[scene.ngeom], mujoco.mjtGeom.mjGEOM_SPHERE, np.array([0.04, 0, 0]),
                    np.array([point[0], point[1], 0.01]), np.eye(3).ravel(), np.array([1.0, 0.8, 0.1, 1.0], dtype=np.float32),
                )  # fmt: skip
                scene.ngeom += 1
        images.append(renderer.render().copy())
    renderer.close()
    return images


def render_clip(clip: MotionClip, out: str | os.PathLike, fps: float = 15.0, width: int = 320, height: int = 240) -> Path:
    """Write ``.mp4``, ``.gif`` or ``.png`` (a strip of 5 frames spread over the clip)."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".mp4", ".gif", ".png"):
        raise UniactInputError(f"{out}: render to .mp4, .gif or .png")
    from PIL import Image

    from uniact_core.atomic import atomic_path

    if suffix == ".png":
        picks = np.linspace(0, clip.num_frames - 1, 5).round().astype(int)
        strip = MotionClip(clip.dof_pos[picks], clip.fps, None if clip.root_pos is None else clip.root_pos[picks],
                           None if clip.root_quat is None else clip.root_quat[picks])  # fmt: skip
        path = None if clip.root_pos is None else clip.root_pos[:: max(1, int(round(clip.fps / 5)))]
        images = _frames(strip, strip.fps, width, height, path)
        with atomic_path(out) as tmp:
            Image.fromarray(np.concatenate(images, axis=1)).save(tmp, format="PNG")
        return out
    images = _frames(clip, fps, width, height)
    with atomic_path(out) as tmp:
        if suffix == ".gif":
            frames = [Image.fromarray(i) for i in images]
            frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0)
        else:
            import imageio.v2 as imageio

            with imageio.get_writer(tmp, format="FFMPEG", fps=fps, codec="libx264", macro_block_size=8) as writer:
                for image in images:
                    writer.append_data(image)
    return out
