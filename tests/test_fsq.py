"""Tests of uniact_fsq.fsq (quantizer) and uniact_fsq.autoencoder (tokenizer network)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
import torch.nn.functional as F
from uniact_fsq.autoencoder import ChunkedDecoder, FSQAutoencoder, FSQConfig, StreamingEncoder
from uniact_fsq.fsq import FSQ

MOTION_LEVELS = [8, 8, 8, 6, 5]


def small_model(downsample: int = 2, causal_encoder: bool = False, hidden: int = 32, input_dim: int = 7, seed: int = 0) -> FSQAutoencoder:
    torch.manual_seed(seed)
    cfg = FSQConfig(input_dim, MOTION_LEVELS, hidden=hidden, downsample=downsample, causal_encoder=causal_encoder)
    return FSQAutoencoder(cfg).eval()


# ---------------------------------------------------------------------------------------------
# FSQ
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("levels", [[8, 5, 3], [8, 8, 8, 6, 5]])
def test_indices_round_trip_all_codes(levels: list[int]) -> None:
    fsq = FSQ(levels)
    indices = torch.arange(fsq.codebook_size)
    codes = fsq.indices_to_codes(indices)
    assert codes.shape == (fsq.codebook_size, len(levels))
    assert codes.min() >= -1 and codes.max() <= 1
    assert torch.equal(fsq.codes_to_indices(codes), indices)
    # Distinct indices are distinct codes (the map is a bijection onto the grid).
    assert torch.unique(codes, dim=0).shape[0] == fsq.codebook_size


def test_codebook_sizes_of_the_paper() -> None:
    assert FSQ([8, 8, 8, 6, 5]).codebook_size == 15360
    assert FSQ([8, 8, 8, 12]).codebook_size == 6144
    assert FSQ([8, 8, 8, 6, 5]).dim == 5


def test_mixed_radix_basis() -> None:
    fsq = FSQ([8, 5, 3])
    # Dimension 0 is the least significant digit: index = d0 + 8*d1 + 40*d2.
    digits = fsq.indices_to_digits(torch.tensor([0, 1, 8, 40, 119]))
    assert digits.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [7, 4, 2]]


@pytest.mark.parametrize("level", [2, 3, 4, 5, 6, 7, 8, 12])
def test_quantized_values_on_grid_with_exactly_L_values(level: int) -> None:
    fsq = FSQ([level, 5])
    z = torch.linspace(-12, 12, 20001)
    z = torch.stack([z, torch.zeros_like(z)], dim=-1).unsqueeze(0)  # [1, N, 2]
    quantized, indices = fsq(z)
    values = torch.unique(quantized[..., 0])
    assert values.numel() == level
    half_width = level // 2
    expected = torch.arange(-half_width, level - half_width, dtype=torch.float32) / half_width
    torch.testing.assert_close(values, expected)
    # Monotone bound: larger z never gets a lower code.
    assert bool((torch.diff(quantized[0, :, 0]) >= 0).all())
    # z = 0 sits on the centre code, for even levels too (the atanh shift).
    assert fsq(torch.zeros(1, 1, 2))[0].abs().max() == 0
    assert torch.equal(fsq.codes_to_indices(quantized), indices)
    assert indices.dtype == torch.int64 and indices.shape == (1, z.shape[1])


def test_straight_through_gradient_is_nonzero() -> None:
    fsq = FSQ(MOTION_LEVELS)
    z = torch.randn(2, 4, 5, requires_grad=True)
    quantized, _ = fsq(z)
    quantized.sum().backward()
    assert z.grad is not None
    assert bool((z.grad.abs() > 0).all())


def test_fsq_rejects_bad_input() -> None:
    with pytest.raises(ValueError):
        FSQ([8, 1])
    with pytest.raises(ValueError):
        FSQ([8, 5])(torch.zeros(1, 2, 3))


def test_fsq_half_precision_input_keeps_dtype() -> None:
    fsq = FSQ(MOTION_LEVELS)
    z = torch.randn(3, 5)
    _q32, _i32 = fsq(z)
    q16, i16 = fsq(z.to(torch.bfloat16))
    assert q16.dtype == torch.bfloat16
    # bf16 input differs from fp32 input only through its own rounding of z.
    _, i_ref = fsq(z.to(torch.bfloat16).float())
    assert torch.equal(i16, i_ref)


# ---------------------------------------------------------------------------------------------
# Autoencoder
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("downsample", [2, 4])
def test_autoencoder_shapes(downsample: int) -> None:
    model = small_model(downsample)
    x = torch.randn(3, 24, 7)
    x_hat, indices = model(x)
    assert x_hat.shape == x.shape
    assert indices.shape == (3, 24 // downsample) and indices.dtype == torch.int64
    assert int(indices.min()) >= 0 and int(indices.max()) < 15360
    assert torch.equal(model.encode(x), indices)
    assert model.decode(indices).shape == (3, 24, 7)


@pytest.mark.parametrize("downsample", [2, 4])
def test_encode_pads_by_repeating_last_frame(downsample: int) -> None:
    model = small_model(downsample)
    x = torch.randn(1, 2 * downsample + 1, 7)
    padded = torch.cat([x, x[:, -1:].expand(-1, downsample - 1, -1)], dim=1)
    assert torch.equal(model.encode(x), model.encode(padded))
    assert model.encode(x).shape == (1, 3)
    assert model(x)[0].shape == x.shape


def test_config_round_trip_and_checkpoint() -> None:
    cfg = FSQConfig(29, [8, 8, 8, 6, 5], hidden=32, downsample=4, causal_encoder=True)
    d = cfg.to_dict()
    assert d["levels"] == [8, 8, 8, 6, 5]
    assert FSQConfig.from_dict(d) == cfg
    with pytest.raises(ValueError):
        FSQConfig.from_dict({**d, "bogus": 1})
    with pytest.raises(ValueError):
        FSQConfig(29, [8, 5], downsample=3)
    model = FSQAutoencoder(cfg)
    clone = FSQAutoencoder.from_checkpoint(model.checkpoint())
    idx = torch.randint(0, 15360, (1, 5))
    torch.testing.assert_close(clone.decode(idx), model.decode(idx), rtol=0, atol=0)


@pytest.mark.parametrize("downsample", [1, 2, 4])
def test_decoder_is_causal(downsample: int) -> None:
    model = small_model(downsample)
    g = torch.Generator().manual_seed(1)
    indices = torch.randint(0, 15360, (1, 12), generator=g)
    base = model.decode(indices)
    for k in (0, 4, 10):
        changed = indices.clone()
        changed[0, k + 1 :] = torch.randint(0, 15360, (12 - k - 1,), generator=g)
        out = model.decode(changed)
        n = (k + 1) * downsample
        torch.testing.assert_close(out[:, :n], base[:, :n], rtol=0, atol=0)
        # ... and the future tokens do matter, so the check above is not vacuous.
        assert not torch.allclose(out[:, n:], base[:, n:])


@pytest.mark.parametrize("downsample", [2, 4])
@pytest.mark.parametrize("pattern", [[1], [3], [2, 1, 4, 1, 1, 5], [7, 1]])
def test_chunked_decoding_equals_offline(downsample: int, pattern: list[int]) -> None:
    model = small_model(downsample)
    indices = torch.randint(0, 15360, (23,), generator=torch.Generator().manual_seed(2))
    with torch.no_grad():
        offline = model.decode(indices.unsqueeze(0))[0]
    decoder = ChunkedDecoder(model)
    chunks, start, i = [], 0, 0
    while start < indices.numel():
        n = pattern[i % len(pattern)]
        out = decoder.push(indices[start : start + n].numpy())  # numpy input is accepted too
        assert out.shape == (min(n, indices.numel() - start) * downsample, 7)
        chunks.append(out)
        start, i = start + n, i + 1
    assert decoder.tokens_seen == indices.numel()
    torch.testing.assert_close(torch.cat(chunks), offline, rtol=0, atol=1e-5)

    # reset() starts a fresh stream.
    decoder.reset()
    torch.testing.assert_close(decoder.push(indices[:4]), offline[: 4 * downsample], rtol=0, atol=1e-5)


@pytest.mark.parametrize("downsample", [2, 4])
def test_candidate_chunks_decode_in_one_batch_as_one_by_one(downsample: int) -> None:
    """push_candidates: each row is the push it stands for, from the same state, and each state it
    returns continues the stream as if that row had been pushed; the decoder itself does not move."""
    model = small_model(downsample)
    g = torch.Generator().manual_seed(3)
    history, rivals, after = (torch.randint(0, 15360, shape, generator=g) for shape in [(5,), (3, 2), (4,)])
    for start in ([], history):  # from a fresh stream and from one under way
        decoder = ChunkedDecoder(model)
        if len(start):
            decoder.push(start)
        before = decoder.state()
        frames, states = decoder.push_candidates(rivals)
        assert frames.shape == (3, 2 * downsample, 7) and decoder.tokens_seen == len(start)
        for row, state in zip(range(3), states):
            decoder.restore(before)
            torch.testing.assert_close(frames[row], decoder.push(rivals[row]), rtol=0, atol=1e-5)
            expected = decoder.push(after)
            decoder.restore(state)
            assert decoder.tokens_seen == len(start) + 2
            torch.testing.assert_close(decoder.push(after), expected, rtol=0, atol=1e-5)
    with pytest.raises(ValueError):
        decoder.push_candidates(torch.zeros(3, dtype=torch.int64))


def test_chunked_decoder_rejects_bad_tokens() -> None:
    decoder = ChunkedDecoder(small_model())
    with pytest.raises(ValueError):
        decoder.push([15360])
    with pytest.raises(ValueError):
        decoder.push(torch.zeros(2, 2, dtype=torch.int64))
    with pytest.raises(ValueError):
        decoder.push([])
    with pytest.raises(TypeError):
        decoder.push(torch.tensor([0.5]))


@pytest.mark.parametrize("downsample", [2, 4])
def test_causal_encoder_ignores_future_frames(downsample: int) -> None:
    model = small_model(downsample, causal_encoder=True)
    x = torch.randn(1, 10 * downsample, 7)
    base = model.encode_latents(x)
    for k in (0, 3, 8):
        changed = x.clone()
        changed[:, (k + 1) * downsample :] = torch.randn_like(changed[:, (k + 1) * downsample :])
        out = model.encode_latents(changed)
        torch.testing.assert_close(out[:, : k + 1], base[:, : k + 1], rtol=0, atol=0)
        assert not torch.allclose(out[:, k + 1 :], base[:, k + 1 :])


def test_default_encoder_looks_ahead() -> None:
    # The non-causal encoder uses centred padding: this documents that it is *not* causal.
    model = small_model(2, causal_encoder=False)
    x = torch.randn(1, 20, 7)
    changed = x.clone()
    changed[:, 10:] += 1.0
    assert not torch.allclose(model.encode_latents(changed)[:, :5], model.encode_latents(x)[:, :5])


@pytest.mark.parametrize("downsample", [2, 4])
def test_streaming_encoder_equals_offline(downsample: int) -> None:
    model = small_model(downsample, causal_encoder=True)
    x = torch.randn(41, 7)
    encoder = StreamingEncoder(model)
    parts, start = [], 0
    for n in [1, 0, 3, 8, 2, 5, 1, 30]:
        parts.append(encoder.push(x[start : start + n]))
        start += n
    parts.append(encoder.flush())
    assert encoder.frames_seen == 41
    assert torch.equal(torch.cat(parts), model.encode(x.unsqueeze(0))[0])
    with pytest.raises(ValueError):
        StreamingEncoder(small_model(2, causal_encoder=False))


def test_training_reduces_reconstruction_error() -> None:
    # lr 1e-3 gives a 10-18x reduction over seeds 0-4; larger rates without warm-up are erratic.
    torch.manual_seed(0)
    n, t, d = 64, 32, 6
    time = torch.arange(t, dtype=torch.float32) / 10.0
    freq = torch.rand(n, 1, d) * 2.0 + 0.5
    phase = torch.rand(n, 1, d) * 2 * math.pi
    amp = torch.rand(n, 1, d) + 0.5
    data = amp * torch.sin(freq * time[None, :, None] * 2 * math.pi / 3 + phase)

    model = FSQAutoencoder(FSQConfig(d, MOTION_LEVELS, hidden=64, downsample=2))
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    with torch.no_grad():
        initial = F.mse_loss(model(data)[0], data).item()
    gen = torch.Generator().manual_seed(0)
    for _ in range(150):
        batch = data[torch.randint(0, n, (16,), generator=gen)]
        loss = F.mse_loss(model(batch)[0], batch)
        opt.zero_grad()
        loss.backward()
        opt.step()
    model.eval()
    with torch.no_grad():
        final = F.mse_loss(model(data)[0], data).item()
        # The trained model's offline decode of its own tokens is what forward() returned.
        idx = model.encode(data[:2])
        np.testing.assert_allclose(model.decode(idx).numpy(), model(data[:2])[0].numpy(), atol=1e-5)
    assert final < initial / 5, (initial, final)
