"""The part-structured FSQ code (`uniact train tokenizer motion --parts`): one sub-code per body
group, one token index over the same codebook size, each part decoded from its own sub-code."""

import json
import math

import numpy as np
import pytest
import torch
from uniact_fsq.autoencoder import ChunkedDecoder, FSQConfig, PartFSQAutoencoder, build_autoencoder
from uniact_fsq.training import train_tokenizer, training_config
from uniact_motion import MotionTokenizer

from uniact_core.motion import MotionClip
from uniact_core.robot import g1


def _part_config(**kw) -> FSQConfig:
    groups = tuple(MotionTokenizer(checkpoint=None).part_groups().values())
    levels = tuple(x for p in MotionTokenizer.default_part_levels for x in p)
    dims = tuple(len(p) for p in MotionTokenizer.default_part_levels)
    return FSQConfig(29, levels, hidden=16, downsample=2, groups=groups, group_dims=dims, **kw)


def test_the_part_code_has_the_single_codes_codebook_and_token_rate():
    config = _part_config()
    assert math.prod(config.levels) == math.prod(MotionTokenizer.default_levels) == 15360
    model = build_autoencoder(config)
    assert isinstance(model, PartFSQAutoencoder) and model.codebook_size == 15360 and len(model.parts) == 4
    x = torch.randn(2, 40, 29)
    x_hat, indices = model(x)
    assert x_hat.shape == x.shape and indices.shape == (2, 20) and int(indices.max()) < 15360
    assert FSQConfig.from_dict(json.loads(json.dumps(config.to_dict()))) == config
    assert "groups" not in FSQConfig(29, (8, 8, 8, 6, 5)).to_dict()  # a single code's record is unchanged


def test_each_part_is_decoded_from_its_own_sub_code_only():
    torch.manual_seed(0)
    model = build_autoencoder(_part_config()).eval()
    x = torch.randn(1, 40, 29)
    arms = list(model.config.groups[2]) + list(model.config.groups[3])
    legs = list(model.config.groups[0])
    moved = x.clone()
    moved[..., arms] += 1.0  # other arms, same legs
    with torch.no_grad():
        a, b = model(x)[0], model(moved)[0]
    assert torch.allclose(a[..., legs], b[..., legs], atol=1e-6)
    assert not torch.allclose(a[..., arms], b[..., arms], atol=1e-3)


def test_streaming_a_part_code_equals_one_offline_decode():
    torch.manual_seed(1)
    model = build_autoencoder(_part_config()).eval()
    indices = torch.randint(0, 15360, (1, 12))
    with torch.no_grad():
        offline = model.decode(indices)[0]
    stream = ChunkedDecoder(model)
    chunks = [stream.push(indices[0, a:b]) for a, b in ((0, 1), (1, 5), (5, 12))]
    assert torch.allclose(torch.cat(chunks), offline, atol=1e-5)


def test_bad_part_layouts_are_refused():
    with pytest.raises(ValueError, match="each feature once"):
        FSQConfig(4, (4, 4), groups=((0, 1), (1, 2, 3)), group_dims=(1, 1))
    with pytest.raises(ValueError, match="group_dims"):
        FSQConfig(4, (4, 4, 4), groups=((0, 1), (2, 3)), group_dims=(1, 1))


def test_a_part_tokenizer_trains_saves_and_loads_in_the_plugin(tmp_path):
    rng = np.random.default_rng(0)
    spec = g1()
    t = np.arange(90)[:, None] / 30
    data = [spec.clip(spec.default_pos + 0.3 * np.sin(2 * np.pi * rng.uniform(0.3, 1.5) * t + rng.uniform(0, 6, 29))).astype(np.float32)
            for _ in range(6)]  # fmt: skip
    groups = tuple(MotionTokenizer(checkpoint=None).part_groups().values())
    config = training_config(levels=(4, 3, 3, 4, 4), groups=groups, group_dims=(2, 1, 1, 1), hidden=16, batch_size=4,
                             window=32, steps=6, eval_every=6, checkpoint_every=6)  # fmt: skip
    train_tokenizer("motion", data, data[:2], 30.0, config, tmp_path / "tok")
    tok = MotionTokenizer(checkpoint=tmp_path / "tok")
    assert tok.codebook_size == 576 and isinstance(tok.loaded[0], PartFSQAutoencoder)
    codes = tok.encode(MotionClip(data[0], 30.0))
    assert len(codes) == 45 and tok.decode(codes).num_frames == 90


def test_cli_parts_takes_the_modalitys_parts_and_refuses_levels(tmp_path):
    from conftest import run_cli

    result = run_cli("train", "tokenizer", "motion", "--data", str(tmp_path), "--parts", "--levels", "8,8,8,6,5",
                     "--out", str(tmp_path / "x"))  # fmt: skip
    assert result.returncode == 2 and "--part-levels" in result.stderr
