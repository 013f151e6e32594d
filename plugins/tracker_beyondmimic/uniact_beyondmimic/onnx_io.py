"""A dependency-free ONNX writer for MLP policies, and metadata helpers.

The ``onnx`` Python package is not a dependency (torch's exporter needs it), and a policy MLP
is four node types, so the protobuf is written by hand here: ``obs → (obs − mean) / std →
[Gemm → Elu]* → Gemm → actions``. onnxruntime reads the result; metadata goes in
``metadata_props`` (JSON values), which onnxruntime exposes as ``custom_metadata_map``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

_FLOAT = 1
_ATTR_INT = 2


def _varint(n: int) -> bytes:
    out = bytearray()
    n &= (1 << 64) - 1
    while True:
        byte = n & 0x7F
        n >>= 7
        if n:
            out.append(byte | 0x80)
        else:
            out.append(byte)
            return bytes(out)


def _key(field: int, wire: int) -> bytes:
    return _varint(field << 3 | wire)


def _int(field: int, value: int) -> bytes:
    return _key(field, 0) + _varint(value)


def _bytes(field: int, value: bytes | str) -> bytes:
    if isinstance(value, str):
        value = value.encode()
    return _key(field, 2) + _varint(len(value)) + value


def _tensor(name: str, array: np.ndarray) -> bytes:
    array = np.ascontiguousarray(array, dtype="<f4")
    dims = b"".join(_int(1, d) for d in array.shape)
    return dims + _int(2, _FLOAT) + _bytes(8, name) + _bytes(9, array.tobytes())


def _node(op: str, inputs: Sequence[str], outputs: Sequence[str], name: str, attrs: Mapping[str, int] = {}) -> bytes:
    body = b"".join(_bytes(1, i) for i in inputs) + b"".join(_bytes(2, o) for o in outputs)
    body += _bytes(3, name) + _bytes(4, op)
    for key, value in attrs.items():
        body += _bytes(5, _bytes(1, key) + _int(3, value) + _int(20, _ATTR_INT))
    return body


def _value_info(name: str, width: int) -> bytes:
    dims = _bytes(1, _bytes(2, "batch")) + _bytes(1, _int(1, width))
    tensor_type = _int(1, _FLOAT) + _bytes(2, dims)
    return _bytes(1, name) + _bytes(2, _bytes(1, tensor_type))


def mlp_to_onnx(
    layers: Sequence[tuple[np.ndarray, np.ndarray]],
    obs_mean: np.ndarray,
    obs_std: np.ndarray,
    metadata: Mapping[str, Any] | None = None,
    input_name: str = "obs",
    output_name: str = "actions",
) -> bytes:
    """ONNX bytes of ``y = MLP((x − mean) / std)`` with ELU between the linear ``layers``
    (``(weight [out, in], bias [out])`` as in ``torch.nn.Linear``). Metadata values are JSON-encoded."""
    nodes, inits = [], [_tensor("obs_mean", obs_mean), _tensor("obs_std", obs_std)]
    nodes.append(_node("Sub", [input_name, "obs_mean"], ["centred"], "normalize_sub"))
    nodes.append(_node("Div", ["centred", "obs_std"], ["h0"], "normalize_div"))
    current = "h0"
    for i, (weight, bias) in enumerate(layers):
        inits += [_tensor(f"w{i}", weight), _tensor(f"b{i}", bias)]
        last = i == len(layers) - 1
        out = output_name if last else f"z{i + 1}"
        nodes.append(_node("Gemm", [current, f"w{i}", f"b{i}"], [out], f"linear{i}", {"transB": 1}))
        if not last:
            nodes.append(_node("Elu", [out], [f"h{i + 1}"], f"elu{i}"))
            current = f"h{i + 1}"
    in_width = int(np.asarray(layers[0][0]).shape[1])
    out_width = int(np.asarray(layers[-1][0]).shape[0])
    graph = b"".join(_bytes(1, n) for n in nodes) + _bytes(2, "policy")
    graph += b"".join(_bytes(5, t) for t in inits)
    graph += _bytes(11, _value_info(input_name, in_width)) + _bytes(12, _value_info(output_name, out_width))
    model = _int(1, 7) + _bytes(2, "uniact_beyondmimic") + _bytes(3, "0.1") + _bytes(7, graph)
    model += _bytes(8, _bytes(1, "") + _int(2, 13))
    for key, value in (metadata or {}).items():
        model += _bytes(14, _bytes(1, key) + _bytes(2, json.dumps(value)))
    return model


def read_mlp(path) -> tuple[list[tuple[np.ndarray, np.ndarray]], np.ndarray, np.ndarray]:
    """``(layers, obs_mean, obs_std)`` of an ONNX file written by :func:`mlp_to_onnx` (reads it
    with the ``onnx`` package, which rsl-rl-lib brings), e.g. to start PPO from a distilled student."""
    import onnx
    from onnx import numpy_helper

    init = {t.name: numpy_helper.to_array(t) for t in onnx.load(str(path)).graph.initializer}
    if "obs_mean" not in init or "w0" not in init:
        raise ValueError(f"{path}: not an MLP policy written by uniact_beyondmimic (no obs_mean / w0)")
    layers, i = [], 0
    while f"w{i}" in init:
        layers.append((init[f"w{i}"].astype(np.float32), init[f"b{i}"].astype(np.float32)))
        i += 1
    return layers, init["obs_mean"].astype(np.float32), init["obs_std"].astype(np.float32)
