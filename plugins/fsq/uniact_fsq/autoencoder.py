"""1-D convolutional FSQ autoencoder with a causal, streamable decoder (paper §3.3, supp. A).

Layout (``H = hidden``, ``d = len(levels)``, ``s = 2`` for the first ``log2(downsample)``
blocks and ``1`` for the others)::

    encoder:  Linear(D→H) → 2 × [Conv(k, stride s) → GELU → ResBlock] → LayerNorm → Linear(H→d) → FSQ
    decoder:  Linear(d→H) → 2 × [ResBlock → CausalUp(k, factor s) → GELU] → LayerNorm → Linear(H→D)

    ResBlock(x) = x + GELU(GroupNorm_per_step(Conv(x)));  then  x + MLP(LayerNorm(x))

Causality, which the streaming pipeline relies on:

* Every decoder convolution is left-padded, so output step ``t`` only sees inputs ``<= t``.
* Upsampling is a *causal transposed convolution* written in its polyphase (sub-pixel) form: a
  causal convolution at token rate produces ``s`` output phases per token, which are then
  interleaved. Frames ``s*k .. s*k+s-1`` therefore depend only on tokens ``<= k``; an ordinary
  ``ConvTranspose1d`` with a kernel wider than its stride would spill into the next token's
  frames, and overlap-add would then need the future token.
* ``nn.GroupNorm`` on ``[B, C, T]`` pools statistics over time, so every frame would depend on
  the whole sequence (future tokens included) and chunked decoding would not reproduce offline
  decoding. GroupNorm is instead applied to each time step on its own (channels grouped, time
  never mixed); LayerNorm and the MLP are per step anyway.

Because of this, a decoder that carries the last ``kernel - 1`` inputs of each convolution from
one call to the next (:class:`ChunkedDecoder`) reproduces offline :meth:`FSQAutoencoder.decode`
exactly, whatever the chunk sizes. With ``causal_encoder=True`` the encoder is causal too (token
``k`` depends only on frames ``< (k + 1) * downsample``) and :class:`StreamingEncoder` tokenizes
live reference motion as it arrives.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn

from uniact_fsq.fsq import FSQ

__all__ = [
    "ChunkedDecoder",
    "ConvCache",
    "FSQAutoencoder",
    "FSQConfig",
    "PartFSQAutoencoder",
    "StreamingEncoder",
    "build_autoencoder",
]

#: Per-layer streaming state: each causal convolution keeps its last ``left_pad`` input steps,
#: keyed by the module object itself (identity hash), so one cache can serve a whole network.
ConvCache = dict[nn.Module, Tensor]

_NUM_BLOCKS = 2


@dataclasses.dataclass(frozen=True)
class FSQConfig:
    """Hyper-parameters of :class:`FSQAutoencoder`; :meth:`to_dict` goes into checkpoints.

    Attributes:
        input_dim: feature size ``D`` of one frame (29 joint positions for the G1).
        levels: FSQ levels; ``prod(levels)`` codes, latent dimension ``len(levels)``.
        hidden: channels of every intermediate layer.
        downsample: frames per token, 1, 2 or 4 (``log2(downsample)`` of the two blocks stride).
        kernel: kernel size of every convolution (upsampling uses ``ceil(kernel / 2)`` taps per
            phase, the polyphase equivalent of a width-``kernel`` transposed convolution).
        expansion: width multiplier of the per-position MLP in each residual block.
        causal_encoder: left-pad the encoder too, so live motion can be tokenized as it arrives.
        norm_groups: GroupNorm groups per time step; ``hidden`` must be divisible by it.
    """

    input_dim: int
    levels: tuple[int, ...]
    hidden: int = 256
    downsample: int = 2
    kernel: int = 7
    expansion: int = 4
    causal_encoder: bool = False
    norm_groups: int = 8
    #: Part-structured code (:class:`PartFSQAutoencoder`): the input features of each part (e.g.
    #: the joints of a body group) and how many of ``levels`` (consecutive, in part order) its
    #: sub-code takes. Empty: one code of the whole frame.
    groups: tuple[tuple[int, ...], ...] = ()
    group_dims: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "levels", tuple(int(level) for level in self.levels))
        object.__setattr__(self, "groups", tuple(tuple(int(i) for i in g) for g in self.groups))
        object.__setattr__(self, "group_dims", tuple(int(n) for n in self.group_dims))
        if self.groups or self.group_dims:
            features = sorted(i for g in self.groups for i in g)
            if features != list(range(self.input_dim)):
                raise ValueError(f"groups must split the {self.input_dim} features into parts, each feature once")
            if len(self.group_dims) != len(self.groups) or min(self.group_dims) < 1 or sum(self.group_dims) != len(self.levels):
                raise ValueError(f"group_dims {list(self.group_dims)} must give each of the {len(self.groups)} parts "
                                 f"at least one of the {len(self.levels)} levels, all of them in all")  # fmt: skip
        if self.input_dim < 1:
            raise ValueError(f"input_dim must be >= 1, got {self.input_dim}")
        if self.downsample not in (1, 2, 4):
            raise ValueError(f"downsample must be 1, 2 or 4 (two blocks of stride <= 2), got {self.downsample}")
        if self.kernel < 2:
            raise ValueError(f"kernel must be >= 2 (strided convolutions need kernel >= stride), got {self.kernel}")
        if self.hidden < 1 or self.expansion < 1:
            raise ValueError("hidden and expansion must be >= 1")
        if self.norm_groups < 1 or self.hidden % self.norm_groups:
            raise ValueError(f"hidden={self.hidden} must be divisible by norm_groups={self.norm_groups}")

    @property
    def num_strided(self) -> int:
        """How many of the two blocks change the time resolution (by a factor 2 each)."""
        return int(math.log2(self.downsample))

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON/YAML-serialisable dict (levels as a list; the part fields only when set, so
        a single code's dict is what it always was)."""
        d = dataclasses.asdict(self)
        d["levels"] = list(self.levels)
        if self.groups:
            d["groups"], d["group_dims"] = [list(g) for g in self.groups], list(self.group_dims)
        else:
            del d["groups"], d["group_dims"]
        return d

    def part_configs(self) -> list[FSQConfig]:
        """One single-code configuration per part (its features, its levels, the same layers)."""
        bounds = np.concatenate([[0], np.cumsum(self.group_dims)]).astype(int)
        common = {"hidden": self.hidden, "downsample": self.downsample, "kernel": self.kernel,
                  "expansion": self.expansion, "causal_encoder": self.causal_encoder, "norm_groups": self.norm_groups}  # fmt: skip
        return [FSQConfig(len(g), self.levels[bounds[k] : bounds[k + 1]], **common) for k, g in enumerate(self.groups)]

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> FSQConfig:
        """Inverse of :meth:`to_dict`; unknown keys are an error so stale checkpoints are noticed."""
        fields = {f.name for f in dataclasses.fields(cls)}
        unknown = set(d) - fields
        if unknown:
            raise ValueError(f"unknown FSQConfig keys: {sorted(unknown)}")
        return cls(**d)


# --------------------------------------------------------------------------------------------
# Building blocks. All operate on [B, T, C] (time before channels, like the public API); only
# the convolutions transpose internally.
# --------------------------------------------------------------------------------------------


class PaddedConv1d(nn.Module):
    """1-D convolution whose output length is ``T / stride`` (``T`` a multiple of ``stride``).

    ``causal=True`` puts all ``kernel - stride`` padding on the left, so output ``j`` depends on
    inputs ``<= j * stride + stride - 1`` (the last input of its own stride window); otherwise the
    padding is centred. Causal instances can stream: given a :data:`ConvCache`, the zero padding
    is replaced by the inputs carried over from the previous call, which is exactly what the
    offline computation would have seen at that position.
    """

    def __init__(self, c_in: int, c_out: int, kernel: int, stride: int = 1, causal: bool = True) -> None:
        super().__init__()
        if kernel < stride:
            raise ValueError(f"kernel ({kernel}) must be >= stride ({stride})")
        self.conv = nn.Conv1d(c_in, c_out, kernel, stride=stride)
        self.stride = stride
        self.causal = causal
        total = kernel - stride
        self.left_pad = total if causal else (total + 1) // 2
        self.right_pad = total - self.left_pad

    def forward(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        """``x [B, T, C_in]`` → ``[B, T / stride, C_out]``; with ``cache``, continue a stream."""
        if x.shape[1] % self.stride:
            raise ValueError(f"sequence length {x.shape[1]} is not a multiple of stride {self.stride}")
        xc = x.transpose(1, 2)
        if cache is None:
            xc = F.pad(xc, (self.left_pad, self.right_pad))
        else:
            if not self.causal:
                raise RuntimeError("only causal convolutions can stream")
            prev = cache.get(self)
            if prev is None:
                prev = xc.new_zeros(xc.shape[0], xc.shape[1], self.left_pad)
            xc = torch.cat([prev, xc], dim=2)
            # Input lengths are multiples of the stride, so the next output window starts exactly
            # `left_pad` steps before the end: those steps are all the next call needs.
            cache[self] = xc[:, :, xc.shape[2] - self.left_pad :]
        return self.conv(xc).transpose(1, 2)


class CausalUpsample(nn.Module):
    """Causal transposed convolution by ``factor`` in polyphase form.

    A transposed convolution with stride ``s`` and kernel ``K`` computes output phase ``p`` of
    token ``k`` as ``sum_j W[p + s*j] x[k - j]`` when its tail is cropped; that is a causal
    convolution over tokens with ``ceil(K / s)`` taps and ``s`` output channel groups, followed by
    interleaving. Written this way it streams with the same cache as any causal convolution.
    """

    def __init__(self, channels: int, kernel: int, factor: int) -> None:
        super().__init__()
        self.factor = factor
        self.conv = PaddedConv1d(channels, channels * factor, math.ceil(kernel / factor), causal=True)

    def forward(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        """``x [B, T, C]`` → ``[B, T * factor, C]``; frames of token ``k`` use tokens ``<= k``."""
        y = self.conv(x, cache)  # [B, T, factor * C], phase-major channel groups
        b, t, _ = y.shape
        return y.reshape(b, t, self.factor, -1).reshape(b, t * self.factor, -1)


class StepGroupNorm(nn.Module):
    """GroupNorm computed independently at every time step (statistics over channel groups only).

    Keeps the network causal and chunking-invariant; see the module docstring.
    """

    def __init__(self, groups: int, channels: int) -> None:
        super().__init__()
        self.norm = nn.GroupNorm(groups, channels)

    def forward(self, x: Tensor) -> Tensor:
        b, t, c = x.shape
        # nn.GroupNorm on [N, C] (no spatial axis) normalises each row over its channel groups.
        return self.norm(x.reshape(b * t, c)).reshape(b, t, c)


class ResBlock(nn.Module):
    """Conv + per-step GroupNorm + GELU residual, then a per-position LayerNorm-MLP residual."""

    def __init__(self, channels: int, kernel: int, expansion: int, groups: int, causal: bool) -> None:
        super().__init__()
        self.conv = PaddedConv1d(channels, channels, kernel, causal=causal)
        self.norm = StepGroupNorm(groups, channels)
        self.mlp_norm = nn.LayerNorm(channels)
        self.mlp = nn.Sequential(
            nn.Linear(channels, channels * expansion),
            nn.GELU(),
            nn.Linear(channels * expansion, channels),
        )

    def forward(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        x = x + F.gelu(self.norm(self.conv(x, cache)))
        return x + self.mlp(self.mlp_norm(x))


class EncoderBlock(nn.Module):
    def __init__(self, cfg: FSQConfig, stride: int) -> None:
        super().__init__()
        causal = cfg.causal_encoder
        self.down = PaddedConv1d(cfg.hidden, cfg.hidden, cfg.kernel, stride=stride, causal=causal)
        self.res = ResBlock(cfg.hidden, cfg.kernel, cfg.expansion, cfg.norm_groups, causal)

    def forward(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        return self.res(F.gelu(self.down(x, cache)), cache)


class DecoderBlock(nn.Module):
    def __init__(self, cfg: FSQConfig, factor: int) -> None:
        super().__init__()
        self.res = ResBlock(cfg.hidden, cfg.kernel, cfg.expansion, cfg.norm_groups, causal=True)
        self.up: nn.Module
        if factor > 1:
            self.up = CausalUpsample(cfg.hidden, cfg.kernel, factor)
        else:
            self.up = PaddedConv1d(cfg.hidden, cfg.hidden, cfg.kernel, causal=True)

    def forward(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        return F.gelu(self.up(self.res(x, cache), cache))


# --------------------------------------------------------------------------------------------
# The autoencoder
# --------------------------------------------------------------------------------------------


class FSQAutoencoder(nn.Module):
    """Motion (or music) tokenizer: ``[B, T, D]`` frames ↔ ``[B, T / downsample]`` FSQ indices."""

    def __init__(self, config: FSQConfig) -> None:
        super().__init__()
        self.config = config
        h = config.hidden
        strides = [2 if i < config.num_strided else 1 for i in range(_NUM_BLOCKS)]

        self.enc_in = nn.Linear(config.input_dim, h)
        self.enc_blocks = nn.ModuleList(EncoderBlock(config, s) for s in strides)
        self.enc_out_norm = nn.LayerNorm(h)
        self.enc_out = nn.Linear(h, len(config.levels))

        self.fsq = FSQ(config.levels)

        self.dec_in = nn.Linear(len(config.levels), h)
        self.dec_blocks = nn.ModuleList(DecoderBlock(config, s) for s in reversed(strides))
        self.dec_out_norm = nn.LayerNorm(h)
        self.dec_out = nn.Linear(h, config.input_dim)

    # -- properties --------------------------------------------------------------------------

    @property
    def downsample(self) -> int:
        return self.config.downsample

    @property
    def codebook_size(self) -> int:
        return self.fsq.codebook_size

    # -- encoder -----------------------------------------------------------------------------

    def pad_frames(self, x: Tensor) -> Tensor:
        """Pad ``[B, T, D]`` to a multiple of ``downsample`` frames by repeating the last frame.

        Repetition (rather than zeros) keeps the padded tail on the motion manifold, so the last
        token describes "hold the final pose" instead of a jump to the zero pose.
        """
        if x.ndim != 3 or x.shape[-1] != self.config.input_dim:
            raise ValueError(f"expected frames [B, T, {self.config.input_dim}], got {tuple(x.shape)}")
        if x.shape[1] == 0:
            raise ValueError("cannot encode an empty sequence")
        rem = (-x.shape[1]) % self.downsample
        if rem:
            x = torch.cat([x, x[:, -1:].expand(-1, rem, -1)], dim=1)
        return x

    def encode_latents(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        """Pre-quantization latents ``[B, ceil(T / downsample), len(levels)]`` (frames padded as in
        :meth:`pad_frames`). ``cache`` continues a stream (causal encoder only, no padding)."""
        if cache is None:
            x = self.pad_frames(x)
        h = self.enc_in(x)
        for block in self.enc_blocks:
            h = block(h, cache)
        return self.enc_out(self.enc_out_norm(h))

    def encode(self, x: Tensor) -> Tensor:
        """Frames ``[B, T, D]`` → ``int64`` indices ``[B, ceil(T / downsample)]``.

        ``T`` is padded to a multiple of ``downsample`` by repeating the last frame first.
        """
        _, indices = self.fsq(self.encode_latents(x))
        return indices

    # -- decoder -----------------------------------------------------------------------------

    def decode_codes(self, codes: Tensor, cache: ConvCache | None = None) -> Tensor:
        """Quantized codes ``[B, N, len(levels)]`` → frames ``[B, N * downsample, D]``."""
        h = self.dec_in(codes)
        for block in self.dec_blocks:
            h = block(h, cache)
        return self.dec_out(self.dec_out_norm(h))

    def decode(self, indices: Tensor, cache: ConvCache | None = None) -> Tensor:
        """``int64`` indices ``[B, N]`` → frames ``[B, N * downsample, D]`` (causal in tokens)."""
        weight = _weight(self)
        indices = torch.as_tensor(indices, device=weight.device)
        if indices.ndim != 2:
            raise ValueError(f"expected indices [B, N], got shape {tuple(indices.shape)}")
        _check_index_range(indices, self.codebook_size)
        codes = self.fsq.indices_to_codes(indices).to(weight.dtype)
        return self.decode_codes(codes, cache)

    # -- training ----------------------------------------------------------------------------

    def forward(self, x: Tensor) -> tuple[Tensor, Tensor]:
        """Training pass: ``x [B, T, D]`` → ``(x_hat [B, T, D], indices [B, ceil(T / ds)])``.

        Gradients reach the encoder through the straight-through quantizer; ``x_hat`` is cropped
        back to ``T`` frames so the loss is simply ``F.mse_loss(x_hat, x)``.
        """
        quantized, indices = self.fsq(self.encode_latents(x))
        x_hat = self.decode_codes(quantized)
        return x_hat[:, : x.shape[1]], indices

    # -- checkpoints -------------------------------------------------------------------------

    def checkpoint(self) -> dict[str, Any]:
        """``{"config": dict, "state_dict": ...}``, loadable with :meth:`from_checkpoint`."""
        return {"config": self.config.to_dict(), "state_dict": self.state_dict()}

    @classmethod
    def from_checkpoint(cls, ckpt: dict[str, Any], map_location: str | torch.device = "cpu") -> FSQAutoencoder:
        """Rebuild a model from :meth:`checkpoint` output (e.g. after ``torch.load``)."""
        model = cls(FSQConfig.from_dict(ckpt["config"]))
        state = {k: v.to(map_location) for k, v in ckpt["state_dict"].items()}
        model.load_state_dict(state)
        return model.to(map_location)


class PartFSQAutoencoder(FSQAutoencoder):
    """A part-structured code: one FSQ sub-code per part of the frame (``config.groups``, e.g. the
    body groups of a humanoid), each from an encoder that sees only that part's features and
    decoded by a decoder that writes only them. The sub-codes together are one FSQ code over
    ``config.levels`` (the parts' levels in part order), so a token is still one index in
    ``0 .. prod(levels) - 1``: the same codebook size, token rate and vocabulary range as a single
    code, while a combination of parts no training frame had is a combination of known codes.

    Every part network has the single code's layers at width ``config.hidden`` (pick a smaller
    hidden for the same compute: ``n`` parts of width ``h / √n`` cost about one of width ``h``)."""

    def __init__(self, config: FSQConfig) -> None:
        nn.Module.__init__(self)
        if not config.groups:
            raise ValueError("a part-structured code needs config.groups")
        self.config = config
        self.parts = nn.ModuleList(FSQAutoencoder(part) for part in config.part_configs())
        self.fsq = FSQ(config.levels)
        self._columns = [list(g) for g in config.groups]
        bounds = np.concatenate([[0], np.cumsum(config.group_dims)]).astype(int)
        self._dims = [slice(int(bounds[k]), int(bounds[k + 1])) for k in range(len(config.groups))]

    def encode_latents(self, x: Tensor, cache: ConvCache | None = None) -> Tensor:
        if cache is None:
            x = self.pad_frames(x)
        return torch.cat([part.encode_latents(x[..., cols], cache) for part, cols in zip(self.parts, self._columns)], dim=-1)

    def decode_codes(self, codes: Tensor, cache: ConvCache | None = None) -> Tensor:
        pieces = [part.decode_codes(codes[..., dims], cache) for part, dims in zip(self.parts, self._dims)]
        out = pieces[0].new_empty(*pieces[0].shape[:-1], self.config.input_dim)
        for piece, cols in zip(pieces, self._columns):
            out[..., cols] = piece
        return out


def build_autoencoder(config: FSQConfig) -> FSQAutoencoder:
    """The autoencoder a configuration describes: a part-structured code when it has groups."""
    return PartFSQAutoencoder(config) if config.groups else FSQAutoencoder(config)


def _weight(model: nn.Module) -> Tensor:
    """A parameter of ``model``: the device and dtype its inputs go to."""
    return next(model.parameters())


def _check_index_range(indices: Tensor, codebook_size: int) -> None:
    if indices.dtype.is_floating_point or indices.dtype == torch.bool:
        raise TypeError(f"indices must be an integer tensor, got {indices.dtype}")
    if indices.numel() and (int(indices.min()) < 0 or int(indices.max()) >= codebook_size):
        raise ValueError(f"indices must lie in [0, {codebook_size}), got [{int(indices.min())}, {int(indices.max())}]")


def _as_index_tensor(indices: Tensor | np.ndarray | Sequence[int], device: torch.device) -> Tensor:
    t = torch.as_tensor(np.asarray(indices) if not isinstance(indices, Tensor) else indices, device=device)
    if t.ndim == 0:
        t = t.reshape(1)
    if t.ndim != 1:
        raise ValueError(f"expected a 1-D sequence of token indices, got shape {tuple(t.shape)}")
    return t


# --------------------------------------------------------------------------------------------
# Streaming
# --------------------------------------------------------------------------------------------


class ChunkedDecoder:
    """Decode a token stream incrementally, reproducing offline :meth:`FSQAutoencoder.decode`.

    Each causal convolution of the decoder keeps its last ``kernel - 1`` input steps between
    calls, so a chunk costs only its own tokens (no re-decoding of history) and the frames equal
    those of one offline decode of the whole stream so far, for any chunk sizes.

    The model is switched to eval mode; decoding runs under ``torch.inference_mode``.
    """

    def __init__(self, model: FSQAutoencoder) -> None:
        self.model = model.eval()
        self._cache: ConvCache = {}
        self.tokens_seen = 0

    def reset(self) -> None:
        """Forget the stream: the next :meth:`push` starts a new sequence."""
        self._cache = {}
        self.tokens_seen = 0

    def state(self) -> tuple[ConvCache, int]:
        """The stream's state after the last :meth:`push`, for :meth:`restore`.

        A push replaces each cache entry with a new tensor (never writes into one), so a shallow
        copy of the dict is a snapshot: keeping one per chunk costs no tensor copies.
        """
        return dict(self._cache), self.tokens_seen

    def restore(self, state: tuple[ConvCache, int]) -> None:
        """Rewind to a :meth:`state`: the next push continues from there (a streaming server
        replacing motion the client has not played yet)."""
        cache, self.tokens_seen = state
        self._cache = dict(cache)

    def push(self, indices: Tensor | np.ndarray | Sequence[int]) -> Tensor:
        """Append ``n >= 1`` tokens; returns their frames ``[n * downsample, D]`` (``float32``)."""
        device = _weight(self.model).device
        idx = _as_index_tensor(indices, device)
        if idx.numel() == 0:
            raise ValueError("push needs at least one token")
        with torch.inference_mode():
            frames = self.model.decode(idx.unsqueeze(0), self._cache)
        self.tokens_seen += idx.numel()
        return frames[0]

    def push_candidates(self, chunks: Tensor | np.ndarray) -> tuple[Tensor, list[tuple[ConvCache, int]]]:
        """``[N, n]`` alternative next chunks, each continuing the current state, in one batched
        decode: ``(frames [N, n * downsample, D], the state after each)``; the decoder itself stays
        where it was. A search scores N continuations for the price of about one push."""
        device = _weight(self.model).device
        idx = torch.as_tensor(np.asarray(chunks) if not isinstance(chunks, Tensor) else chunks, device=device)
        if idx.ndim != 2 or idx.shape[1] == 0:  # one chunk per row, all of one length
            raise ValueError(f"expected candidate chunks [N, n >= 1], got shape {tuple(idx.shape)}")
        rows = idx.shape[0]
        cache: ConvCache = {m: v.expand(rows, *v.shape[1:]) for m, v in self._cache.items()}
        with torch.inference_mode():
            frames = self.model.decode(idx, cache)
        seen = self.tokens_seen + idx.shape[1]
        return frames, [({m: v[r : r + 1] for m, v in cache.items()}, seen) for r in range(rows)]


class StreamingEncoder:
    """Tokenize live frames as they arrive (requires ``causal_encoder=True``).

    Frames are buffered until a whole token's worth (``downsample`` frames) is available; each
    :meth:`push` returns the indices of the tokens completed by it (possibly none). After the
    last frame, :meth:`flush` pads a partial token by repeating the last frame, so the
    concatenated output equals offline :meth:`FSQAutoencoder.encode` of the whole stream.
    """

    def __init__(self, model: FSQAutoencoder) -> None:
        if not model.config.causal_encoder:
            raise ValueError("StreamingEncoder needs a model built with causal_encoder=True")
        self.model = model.eval()
        self._cache: ConvCache = {}
        self._pending: Tensor | None = None
        self.frames_seen = 0

    def reset(self) -> None:
        """Forget the stream."""
        self._cache = {}
        self._pending = None
        self.frames_seen = 0

    def push(self, frames: Tensor | np.ndarray) -> Tensor:
        """Append frames ``[n, D]`` (``n >= 0``); returns ``int64`` indices of completed tokens."""
        weight = _weight(self.model)
        x = torch.as_tensor(frames, dtype=weight.dtype, device=weight.device)
        if x.ndim != 2 or x.shape[1] != self.model.config.input_dim:
            raise ValueError(f"expected frames [n, {self.model.config.input_dim}], got {tuple(x.shape)}")
        self.frames_seen += x.shape[0]
        if self._pending is not None:
            x = torch.cat([self._pending, x], dim=0)
        n_full = (x.shape[0] // self.model.downsample) * self.model.downsample
        self._pending = x[n_full:] if n_full < x.shape[0] else None
        return self._encode(x[:n_full])

    def flush(self) -> Tensor:
        """Emit the partial last token (padded by repeating its last frame), if any."""
        if self._pending is None:
            return self._encode(_weight(self.model).new_zeros(0, self.model.config.input_dim))
        pending, self._pending = self._pending, None
        rem = (-pending.shape[0]) % self.model.downsample
        return self._encode(torch.cat([pending, pending[-1:].expand(rem, -1)], dim=0))

    def _encode(self, x: Tensor) -> Tensor:
        """Whole tokens' worth of frames ``[k * downsample, D]`` → ``k`` indices, continuing the stream."""
        if x.shape[0] == 0:
            return torch.empty(0, dtype=torch.int64, device=x.device)
        with torch.inference_mode():
            _, indices = self.model.fsq(self.model.encode_latents(x.unsqueeze(0), self._cache))
        return indices[0]
