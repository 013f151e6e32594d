"""Finite Scalar Quantization (Mentzer et al., 2023, "FSQ: VQ-VAE Made Simple").

Each latent dimension ``i`` is squashed into a bounded interval and rounded to one of
``levels[i]`` integers; the tuple of per-dimension integers *is* the code, so there is no
learned codebook, no commitment loss and no dead codes. A code is identified with one integer
``0 .. prod(levels) - 1`` through a mixed-radix number system (dimension 0 is the least
significant digit), which is the local code a modality tokenizer hands to the vocabulary.

The bound follows the reference implementation (paper appendix A.1, also used by
``vector-quantize-pytorch``) rather than the paper's shorthand ``round(tanh(z) * L)``: that
shorthand would give ``2L + 1`` values, whereas the reference maps onto exactly ``L`` values,
including for even ``L`` (see :meth:`FSQ.bound`). Index conventions are identical to
``vector_quantize_pytorch.FSQ`` so codes are interchangeable with it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import torch
from torch import Tensor, nn

__all__ = ["FSQ", "round_ste"]


def round_ste(x: Tensor) -> Tensor:
    """Round in the forward pass, identity in the backward pass (straight-through estimator).

    Rounding has zero gradient almost everywhere; passing the gradient through unchanged is what
    lets the encoder learn through the quantizer.
    """
    return x + (x.round() - x).detach()


class FSQ(nn.Module):
    """Finite scalar quantizer over the last dimension of its input.

    Args:
        levels: number of quantization levels per latent dimension, each ``>= 2``. The latent
            dimension is ``len(levels)`` and the codebook size is ``prod(levels)``.
        eps: widens the tanh range a little so that the outermost levels are actually reached
            after rounding (``tanh`` never attains ``±1``).

    Quantized values are normalised to ``[-1, 1]``: dimension ``i`` takes the values
    ``k / (L_i // 2)`` for integer ``k`` in ``[-(L_i // 2), L_i - 1 - L_i // 2]`` (so for even
    ``L`` the grid is asymmetric, e.g. ``L = 8`` → ``-1, -0.75, ..., 0.75``).
    """

    _levels: Tensor
    _basis: Tensor
    _half_width: Tensor
    _offset: Tensor
    _half_l: Tensor
    _shift: Tensor

    def __init__(self, levels: Sequence[int], eps: float = 1e-3) -> None:
        super().__init__()
        levels = [int(level) for level in levels]
        if not levels:
            raise ValueError("FSQ needs at least one level")
        if any(level < 2 for level in levels):
            raise ValueError(f"every FSQ level must be >= 2, got {levels}")
        self.levels: list[int] = levels
        self.dim: int = len(levels)
        self.codebook_size: int = math.prod(levels)
        if self.codebook_size > 2**62:
            raise ValueError(f"codebook of size {self.codebook_size} does not fit int64 indices")
        self.eps = float(eps)

        levels_t = torch.tensor(levels, dtype=torch.int64)
        # Non-persistent: everything is derived from `levels`, which travels in the model config;
        # keeping it out of the state dict means checkpoints cannot disagree with the config.
        self.register_buffer("_levels", levels_t, persistent=False)
        # Mixed radix: index = sum_i digit_i * prod_{j<i} L_j.
        self.register_buffer("_basis", torch.cumprod(torch.tensor([1] + levels[:-1]), 0), persistent=False)
        self.register_buffer("_half_width", levels_t // 2, persistent=False)

        # Bound constants are computed in float64 once, then stored as float32, so that the
        # shift for even levels (an atanh close to the edge for small L) is not degraded.
        levels_f = levels_t.to(torch.float64)
        half_l = (levels_f - 1) * (1 + self.eps) / 2
        offset = torch.where(levels_t % 2 == 0, 0.5, 0.0).to(torch.float64)
        shift = torch.atanh(offset / half_l)
        self.register_buffer("_half_l", half_l.float(), persistent=False)
        self.register_buffer("_offset", offset.float(), persistent=False)
        self.register_buffer("_shift", shift.float(), persistent=False)

    def extra_repr(self) -> str:
        return f"levels={self.levels}, codebook_size={self.codebook_size}"

    def bound(self, z: Tensor) -> Tensor:
        """Squash ``z`` so that rounding yields exactly ``L`` integers per dimension.

        For odd ``L`` the range ``(-(L-1)/2, (L-1)/2)`` rounds to ``L`` symmetric integers. For
        even ``L`` there is no symmetric set of ``L`` integers, so the range is moved down by half
        a step (``offset = 0.5``); shifting the tanh input by ``atanh(offset / half_l)`` keeps
        ``z = 0`` mapped to ``0`` so an untrained encoder starts at the centre code.
        """
        return torch.tanh(z + self._shift) * self._half_l - self._offset

    def quantize(self, z: Tensor) -> Tensor:
        """Bound, round (straight-through) and normalise to ``[-1, 1]``; same shape as ``z``."""
        return round_ste(self.bound(z)) / self._half_width

    def codes_to_indices(self, codes: Tensor) -> Tensor:
        """Normalised codes ``[..., dim]`` → ``int64`` indices ``[...]``."""
        self._check_last_dim(codes)
        digits = (codes * self._half_width + self._half_width).round().to(torch.int64)
        return (digits * self._basis).sum(dim=-1)

    def indices_to_digits(self, indices: Tensor) -> Tensor:
        """``int64`` indices ``[...]`` → per-dimension level indices ``[..., dim]`` in ``0 .. L-1``."""
        indices = torch.as_tensor(indices, device=self._basis.device).to(torch.int64)
        return (indices.unsqueeze(-1) // self._basis) % self._levels

    def indices_to_codes(self, indices: Tensor) -> Tensor:
        """``int64`` indices ``[...]`` → normalised ``float32`` codes ``[..., dim]``."""
        digits = self.indices_to_digits(indices)
        return ((digits - self._half_width) / self._half_width).to(torch.float32)

    def forward(self, z: Tensor) -> tuple[Tensor, Tensor]:
        """Quantize ``z`` of shape ``[..., dim]`` (typically ``[B, T, dim]``).

        Returns:
            ``(quantized, indices)``: ``quantized`` has the shape and dtype of ``z`` and carries
            straight-through gradients; ``indices`` is ``int64`` of shape ``z.shape[:-1]``.
        """
        self._check_last_dim(z)
        orig_dtype = z.dtype
        # Rounding in half precision can land on the wrong level near bin edges, and the index
        # arithmetic must be exact: always quantize in at least float32.
        if z.dtype not in (torch.float32, torch.float64):
            z = z.float()
        quantized = self.quantize(z)
        indices = self.codes_to_indices(quantized.detach())
        return quantized.to(orig_dtype), indices

    def _check_last_dim(self, x: Tensor) -> None:
        if x.shape[-1] != self.dim:
            raise ValueError(f"expected last dimension {self.dim} (len(levels)), got shape {tuple(x.shape)}")
