"""A lean Qwen2 forward for generation: a preallocated (static) KV cache and fused projections.

``transformers``' ``Qwen2Model.forward`` spends most of a decode step of the 6 M-parameter demo
model in Python: module calls, output capturing, mask construction, the dynamic cache's
``torch.cat`` per layer and step. The same arithmetic as ~13 tensor ops per layer costs a
fraction of it (issue 16; figures in docs/STREAMING.md). :class:`StaticQwen2` reads the
weights of a loaded ``Qwen2ForCausalLM`` and computes exactly its forward pass (RMSNorm, rotary
embedding, grouped-query attention, SwiGLU), checked against it in tests/test_kv_decode.py.

Only what it reproduces exactly is accepted (:func:`supported`): default rotary embedding, no
sliding-window layers, SiLU, plain ``nn.Linear`` projections. Anything else generates through
``transformers`` as before.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F


def supported(lm) -> str | None:
    """None when :class:`StaticQwen2` computes ``lm``'s forward exactly, else why not."""
    model = getattr(lm, "model", None)
    config = getattr(lm, "config", None)
    if type(model).__name__ != "Qwen2Model" or config is None:
        return f"not a Qwen2 model ({type(model).__name__})"
    rotary = getattr(model, "rotary_emb", None)
    if getattr(rotary, "rope_type", "default") != "default" or getattr(rotary, "attention_scaling", 1.0) != 1.0:
        return "rotary embedding with scaling"
    if any(t != "full_attention" for t in getattr(config, "layer_types", None) or ()):
        return "sliding-window layers"
    if getattr(config, "hidden_act", "silu") != "silu":
        return f"activation {config.hidden_act}"
    for layer in model.layers:
        linears = (layer.self_attn.q_proj, layer.self_attn.k_proj, layer.self_attn.v_proj, layer.self_attn.o_proj,
                   layer.mlp.gate_proj, layer.mlp.up_proj, layer.mlp.down_proj)  # fmt: skip
        if any(type(m) is not torch.nn.Linear for m in linears):  # LoRA layers and the like
            return "projections are not plain Linear layers"
    return None


@dataclass
class KVCache:
    """Keys and values of every layer, ``[layers, rows, kv_heads, capacity, head_dim]``, filled up
    to ``length``. ``rows`` sequences advance together (one position each per step);
    ``valid`` (``[rows, capacity]``, None: every position) marks the positions a row attends to,
    so a shorter sequence can be left-padded to the others' length (classifier-free guidance:
    the conditional and the unconditional prompt in one batch)."""

    k: torch.Tensor
    v: torch.Tensor
    cos: torch.Tensor  # [capacity, head_dim]: the rotary table of every position it can hold
    sin: torch.Tensor
    length: int = 0
    valid: torch.Tensor | None = None

    @property
    def capacity(self) -> int:
        return self.k.shape[3]

    @property
    def rows(self) -> int:
        return self.k.shape[1]


class StaticQwen2:
    """``lm.model``'s forward on one sequence (or a few, side by side) with a :class:`KVCache`;
    returns the last position's final hidden state (the head is applied by the caller, on the
    rows it allows).

    The fused weights are copies: :func:`static_model` rebuilds them when a parameter changes
    (its version counter moves on an in-place update such as a training step).
    """

    def __init__(self, lm):
        config = lm.config
        model = lm.model
        self.hidden = config.hidden_size
        self.heads = config.num_attention_heads
        self.kv_heads = config.num_key_value_heads
        self.head_dim = getattr(config, "head_dim", None) or self.hidden // self.heads
        self.eps = float(config.rms_norm_eps)
        self.scale = self.head_dim**-0.5
        self.inv_freq = model.rotary_emb.inv_freq.detach().float().clone()
        self.dtype = model.embed_tokens.weight.dtype
        q, kv = self.heads * self.head_dim, self.kv_heads * self.head_dim
        self.split = (q, kv, kv)
        # Plain tensors made outside inference mode, so they serve both modes.
        with torch.inference_mode(False), torch.no_grad():
            self.embed = model.embed_tokens.weight.detach()
            self.layers = []
            for layer in model.layers:
                a, m = layer.self_attn, layer.mlp
                self.layers.append((
                    layer.input_layernorm.weight.detach(),
                    torch.cat([a.q_proj.weight, a.k_proj.weight, a.v_proj.weight]).detach().contiguous(),
                    torch.cat([a.q_proj.bias, a.k_proj.bias, a.v_proj.bias]).detach().contiguous(),
                    a.o_proj.weight.detach(),
                    layer.post_attention_layernorm.weight.detach(),
                    torch.cat([m.gate_proj.weight, m.up_proj.weight]).detach().contiguous(),
                    m.down_proj.weight.detach(),
                ))  # fmt: skip
            self.norm = model.norm.weight.detach()

    def new_cache(self, capacity: int, rows: int = 1) -> KVCache:
        """An empty cache for ``capacity`` positions (the prompt plus every token to generate) of
        ``rows`` sequences."""
        shape = (len(self.layers), rows, self.kv_heads, capacity, self.head_dim)
        positions = torch.arange(capacity, dtype=torch.float32)
        freqs = positions[:, None] * self.inv_freq[None, :]
        emb = torch.cat((freqs, freqs), dim=-1)
        return KVCache(torch.empty(shape, dtype=self.dtype), torch.empty(shape, dtype=self.dtype),
                       emb.cos().to(self.dtype), emb.sin().to(self.dtype))  # fmt: skip

    def _rotate(self, x: torch.Tensor, cos: torch.Tensor, sin: torch.Tensor) -> torch.Tensor:
        half = self.head_dim // 2
        rotated = torch.cat((-x[..., half:], x[..., :half]), dim=-1)
        return x * cos + rotated * sin

    def forward(self, ids: torch.Tensor, cache: KVCache, add: torch.Tensor | None = None) -> torch.Tensor:
        """Feed ``ids`` ([T] rows of one sequence, or [rows, T], at positions ``cache.length`` on);
        the last one's hidden state ([hidden], or [rows, hidden]). ``add`` ([T, hidden] or
        [rows, T, hidden]) is added to their input embeddings (condition vectors)."""
        single = ids.dim() == 1
        if single:
            ids = ids[None]
            add = None if add is None else add[None]
        b, n, start = ids.shape[0], ids.shape[1], cache.length
        end = start + n
        if end > cache.capacity:
            raise ValueError(f"KV cache holds {cache.capacity} positions, {end} needed")
        if b != cache.rows:
            raise ValueError(f"KV cache holds {cache.rows} sequences, {b} given")
        cos, sin = cache.cos[start:end], cache.sin[start:end]
        x = F.embedding(ids, self.embed)  # [B, T, hidden]
        if add is not None:
            x = x + add.to(x.dtype)
        causal = False
        if cache.valid is not None and n == 1:  # one step of left-padded rows: every real position so far
            mask = cache.valid[:, None, None, :end]
        elif cache.valid is not None:  # left-padded rows: each attends to its own positions only
            mask = torch.ones(n, end, dtype=torch.bool).tril(start) & cache.valid[:, None, :end]
            # a padding position attends to itself, so no softmax row is empty (a NaN in its values
            # would reach the real positions through their zero weights)
            mask[:, torch.arange(n), start + torch.arange(n)] = True
            mask = mask[:, None]  # [B, 1, T, end]: every head alike
        elif n > 1 and start > 0:  # a chunk after a prefix: causal within the chunk, all of the prefix
            mask = torch.ones(n, end, dtype=torch.bool).tril(start)
        else:
            mask = None
            causal = n > 1 and start == 0
        for i, (w_in, w_qkv, b_qkv, w_o, w_post, w_gate_up, w_down) in enumerate(self.layers):
            h = F.rms_norm(x, (self.hidden,), w_in, self.eps)
            q, k, v = F.linear(h, w_qkv, b_qkv).split(self.split, dim=-1)
            q = self._rotate(q.view(b, n, self.heads, self.head_dim).transpose(1, 2), cos, sin)
            k = self._rotate(k.view(b, n, self.kv_heads, self.head_dim).transpose(1, 2), cos, sin)
            cache.k[i, :, :, start:end] = k
            cache.v[i, :, :, start:end] = v.view(b, n, self.kv_heads, self.head_dim).transpose(1, 2)
            att = F.scaled_dot_product_attention(q, cache.k[i, :, :, :end], cache.v[i, :, :, :end],
                                                 attn_mask=mask, is_causal=causal, scale=self.scale,
                                                 enable_gqa=self.heads != self.kv_heads)  # fmt: skip
            x = x + F.linear(att.transpose(1, 2).reshape(b, n, -1), w_o)
            h = F.rms_norm(x, (self.hidden,), w_post, self.eps)
            gate, up = F.linear(h, w_gate_up).chunk(2, dim=-1)
            x = x + F.linear(F.silu(gate) * up, w_down)
        cache.length = end
        out = F.rms_norm(x[:, -1], (self.hidden,), self.norm, self.eps)
        return out[0] if single else out


def _version(lm) -> tuple:
    return tuple((p.data_ptr(), p._version) for p in lm.model.parameters())


def static_model(owner, lm) -> StaticQwen2 | None:
    """The :class:`StaticQwen2` of ``lm``, kept on ``owner`` (the generator) between calls and rebuilt
    when ``lm`` or any of its parameters changed; None when ``lm`` is not :func:`supported`."""
    key = (id(lm), _version(lm))
    cached = getattr(owner, "_static_lm_cache", None)
    if cached is not None and cached[0] == key:
        return cached[1]
    value = StaticQwen2(lm) if supported(lm) is None else None
    owner._static_lm_cache = (key, value)
    return value
