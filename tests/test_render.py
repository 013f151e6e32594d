"""Renders of the real G1 (meshes from the cached holosoma-retargeting wheel). Small frames keep
these fast on software GL; the default size and the camera framing are checked once each."""

import numpy as np
import pytest
from conftest import meshes_cached

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

needs_meshes = pytest.mark.skipif(not meshes_cached(), reason="holosoma-retargeting wheel not cached (make install)")


def raise_arm(frames=15):
    spec = g1()
    dof = np.tile(spec.default_pos, (frames, 1))
    dof[:, spec.index("right_shoulder_roll_joint")] = np.linspace(-0.2, -1.4, frames)
    return MotionClip(dof, 30.0)


def test_meshes_fold_onto_moving_bodies():
    pytest.importorskip("mujoco")
    if not meshes_cached():
        pytest.skip("holosoma-retargeting wheel not cached")
    from uniact_core.g1_meshes import visual_geoms
    from uniact_core.g1_model import build_model
    from uniact_core.render_scene import render_model

    geoms = visual_geoms()
    assert {"head_link.STL", "left_rubber_hand.STL", "torso_link.STL"} <= {g.mesh for g in geoms}
    assert {g.body for g in geoms} <= set(g1().body_names)
    head = next(g for g in geoms if g.mesh == "head_link.STL")
    assert head.body == "torso_link"  # a fixed link, folded into its moving parent
    render, physics = render_model(), build_model(scene=False)
    # The physics stays the physics model's: same bodies, masses, joint frames.
    assert render.nbody == physics.nbody and np.allclose(render.body_mass, physics.body_mass)
    assert np.allclose(render.body_pos, physics.body_pos) and np.allclose(render.jnt_range, physics.jnt_range)


@needs_meshes
def test_png_strip_gif_and_framing(tmp_path):
    from PIL import Image

    from uniact_core.render import render_clip

    png = render_clip(raise_arm(), tmp_path / "a.png", size=(160, 120))
    image = np.asarray(Image.open(png))
    assert image.shape == (120, 5 * 160, 3)
    first, last = image[:, :160].astype(int), image[:, -160:].astype(int)
    assert np.abs(first - last).mean() > 0.5  # the arm moved between the first and last frame
    gif = render_clip(raise_arm(), tmp_path / "a.gif", fps=10, size=(160, 120))
    assert Image.open(gif).n_frames == 5
    # Default 640x480: the robot (light shell over a darker floor/sky) spans over half the height.
    still = np.asarray(Image.open(render_clip(raise_arm(), tmp_path / "b.png", strip=1))).astype(int)
    assert still.shape == (480, 640, 3)
    sky = np.abs(still - still[5, 5]).sum(axis=2) < 30
    rows = np.flatnonzero((~sky[:, 280:360]).any(axis=1) & (still[:, 280:360].min(axis=(1, 2)) < 80))
    assert rows.max() - rows.min() > 240


@needs_meshes
def test_paths_drawn_and_mp4(tmp_path):
    from PIL import Image

    from uniact_core.render import render_clip, render_side_by_side

    clip = raise_arm(30)
    clip.root_pos = np.stack([np.linspace(0, 1, 30), np.zeros(30), np.full(30, 0.757)], axis=1).astype(np.float32)
    clip.root_quat = np.tile(np.array([1, 0, 0, 0], dtype=np.float32), (30, 1))
    target = np.stack([np.linspace(0, 2, 20), np.full(20, -0.4)], axis=1)  # beside the walked line

    def count(path, rgb):
        image = np.asarray(Image.open(path)).astype(int)
        return int((np.abs(image - np.array(rgb)).max(axis=2) < 60).sum())

    drawn = tmp_path / "t.png"
    render_clip(clip, drawn, size=(160, 120), strip=1, camera="side", target_path=target)
    plain = render_clip(raise_arm(30), tmp_path / "u.png", size=(160, 120), strip=1, camera="side")
    assert count(drawn, (255, 140, 25)) >= 10 and count(plain, (255, 140, 25)) == 0  # orange target
    assert count(drawn, (40, 115, 240)) >= 5 and count(plain, (40, 115, 240)) == 0  # blue walked path
    mp4 = render_side_by_side(clip, raise_arm(10), tmp_path / "s.mp4", fps=10, size=(160, 120), camera="side")
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(mp4))
    meta = next(reader)
    # 30 reference frames at 30 fps -> 10 at 10 fps; the 10-frame clip holds its last pose after 3.
    assert meta["size"] == (320, 120) and sum(1 for _ in reader) == 10


def test_bad_arguments(tmp_path):
    from uniact_core.render import parse_size, render_clip

    with pytest.raises(UniactInputError, match=r"\.mp4, \.gif or \.png"):
        render_clip(raise_arm(), tmp_path / "a.bmp")
    assert parse_size("641x480") == (640, 480)
    with pytest.raises(UniactInputError, match="640x480"):
        parse_size("big")


@needs_meshes
def test_cli_render_and_track_render(tmp_path):
    from conftest import run_cli, wheel_available
    from PIL import Image

    clip = tmp_path / "arm.npz"
    raise_arm(30).save(clip)
    out = tmp_path / "arm.png"
    done = run_cli("render", str(clip), "--out", str(out), "--size", "160x120", "--camera", "front", "--strip", "1")
    assert done.returncode == 0, done.stderr
    assert np.asarray(Image.open(out)).shape == (120, 160, 3)
    bad = run_cli("render", str(clip), "--out", str(out), "--camera", "top")
    assert bad.returncode == 2 and "follow, side, front" in bad.stderr + bad.stdout
    if not wheel_available():
        return
    side = tmp_path / "side.png"
    done = run_cli("track", str(clip), "--tracker", "pd", "--out", str(tmp_path / "r.npz"),
                   "--render", str(side), "--size", "160x120")
    assert done.returncode == 0, done.stderr
    assert np.asarray(Image.open(side)).shape == (120, 320, 3)  # reference | tracked


@needs_meshes
def test_a_recorded_target_is_drawn_without_asking(tmp_path):
    """`uniact generate --trajectory` saves the target path in the clip: `uniact render CLIP` draws it
    (orange) beside the walked root (blue) with no --trajectory."""
    from PIL import Image

    from uniact_core.render import recorded_target

    clip = raise_arm(30)
    clip.root_pos = np.stack([np.linspace(0, 1, 30), np.zeros(30), np.full(30, 0.757)], axis=1).astype(np.float32)
    clip.root_quat = np.tile(np.array([1, 0, 0, 0], dtype=np.float32), (30, 1))
    clip.meta["target_path"] = [[0.0, -0.4], [2.0, -0.4]]
    clip.save(tmp_path / "walk.npz")
    from conftest import run_cli

    out = tmp_path / "walk.png"
    done = run_cli("render", str(tmp_path / "walk.npz"), "--out", str(out), "--size", "160x120", "--camera", "side", "--strip", "1")
    assert done.returncode == 0, done.stderr
    image = np.asarray(Image.open(out)).astype(int)
    assert int((np.abs(image - np.array((255, 140, 25))).max(axis=2) < 60).sum()) >= 10
    clip.meta["target_path"] = [[0.0, "x"]]
    with pytest.raises(UniactInputError, match="target_path"):
        recorded_target(clip)
