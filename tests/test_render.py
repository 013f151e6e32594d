import numpy as np
import pytest

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.render import render_clip
from uniact_core.robot import g1


def raise_arm(frames=15):
    spec = g1()
    dof = np.tile(spec.default_pos, (frames, 1))
    dof[:, spec.index("right_shoulder_roll_joint")] = np.linspace(-0.2, -1.4, frames)
    return MotionClip(dof, 30.0)


def test_png_strip_and_gif(tmp_path):
    from PIL import Image

    png = render_clip(raise_arm(), tmp_path / "a.png", width=160, height=120)
    image = np.asarray(Image.open(png))
    assert image.shape == (120, 5 * 160, 3)
    first, last = image[:, :160].astype(int), image[:, -160:].astype(int)
    assert np.abs(first - last).mean() > 0.5  # the arm moved between the first and last frame
    gif = render_clip(raise_arm(), tmp_path / "a.gif", fps=10, width=160, height=120)
    assert Image.open(gif).n_frames == 5


def test_trajectory_is_drawn(tmp_path):
    from PIL import Image

    clip = raise_arm(30)
    clip.root_pos = np.stack([np.linspace(0, 1, 30), np.zeros(30), np.full(30, 0.757)], axis=1).astype(np.float32)
    clip.root_quat = np.tile(np.array([1, 0, 0, 0], dtype=np.float32), (30, 1))
    def yellow(path):
        image = np.asarray(Image.open(path)).astype(int)
        return int(((image[..., 0] > 180) & (image[..., 1] > 140) & (image[..., 2] < 90)).sum())

    with_path = yellow(render_clip(clip, tmp_path / "t.png", width=160, height=120))
    without = yellow(render_clip(raise_arm(30), tmp_path / "u.png", width=160, height=120))
    assert with_path >= 10 and without == 0


def test_unknown_format(tmp_path):
    with pytest.raises(UniactInputError, match=r"\.mp4, \.gif or \.png"):
        render_clip(raise_arm(), tmp_path / "a.bmp")
