"""Bounds on user input, checked on the raw values *before* any work that scales with them.

Every size that drives an allocation (points after resampling, frames after a change of rate,
seconds of motion, JSON nesting) is computed from the input's numbers first and refused with one
line when it is out of range, so no input can make a command allocate gigabytes or loop for hours
before it is told no.
"""

from __future__ import annotations

import math
import numbers
import re
from typing import Any

from uniact_core.errors import UniactInputError

MIN_FPS = 1.0  # a motion sampled slower than once a second is not a motion (and resampling it to 50 Hz explodes)
MAX_FPS = 1000.0  # beyond any motion capture or control loop
MAX_COORDINATE_M = 5000.0  # a walk a few km from its origin is a unit mistake (mm? 1e300?), not a walk
MIN_SPEED = 0.01  # m/s: slower and a short path becomes millions of points
MAX_SPEED = 20.0  # m/s: faster than any legged robot
MAX_RESAMPLED_FRAMES = 2_000_000  # frames any resampling may produce (~11 h at 50 Hz; 230 MB of joints)
MAX_JSON_DEPTH = 32  # the deepest legitimate message or file is 3 levels ({"trajectory": {"positions": [[x, y]]}})
MAX_FILE_BYTES = 16 * 2**20  # a trajectory file larger than this is not one (16 MiB of JSON: ~800k points, ~100 MB parsed)


def number(value: Any, what: str, low: float | None = None, high: float | None = None, *,
           low_open: bool = False, allow_inf: bool = False) -> float:  # fmt: skip
    """``value`` as a float within ``[low, high]`` (``(low, high]`` with ``low_open``), else one line.

    Booleans are refused: JSON ``true`` is not the number 1.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise UniactInputError(f"{what} must be a number, got {value!r}")
    try:
        value = float(value)
    except OverflowError:  # an int beyond float range
        raise UniactInputError(f"{what} is out of range") from None
    if math.isnan(value) or (math.isinf(value) and not allow_inf):
        raise UniactInputError(f"{what} must be a finite number, got {value}")
    too_low = low is not None and (value <= low if low_open else value < low)
    if too_low or (high is not None and value > high):
        bounds = f"{'(' if low_open else '['}{'-inf' if low is None else f'{low:g}'}, {'inf' if high is None else f'{high:g}'}]"
        raise UniactInputError(f"{what} must be in {bounds}, got {value:g}")
    return value


def fps(value: Any, what: str = "fps") -> float:
    return number(value, what, MIN_FPS, MAX_FPS)


def resampled_frames(duration_s: float, rate: float, what: str = "motion") -> int:
    """Frames a resampling to ``rate`` will allocate; refused before it happens when absurd."""
    n = duration_s * rate
    if not math.isfinite(n) or n > MAX_RESAMPLED_FRAMES:
        raise UniactInputError(
            f"{what} of {duration_s:.6g} s at {rate:g} fps would be {n:.3g} frames; the limit is {MAX_RESAMPLED_FRAMES:,}"
        )
    return max(1, round(n))


# -- JSON -----------------------------------------------------------------------------------------

# A JSON string literal (unrolled loop: linear time, no backtracking). Brackets inside strings do
# not nest, so strings are blanked out before counting.
_STRING = re.compile(r'"[^"\\]*(?:\\.[^"\\]*)*"', re.DOTALL)


def json_depth(text: str) -> int:
    """Deepest bracket nesting of JSON text, computed without parsing (so without recursion)."""
    import numpy as np

    bare = _STRING.sub('""', text)
    raw = np.frombuffer(bare.encode("utf-8", "surrogatepass"), dtype=np.uint8)
    opens = (raw == ord("[")) | (raw == ord("{"))
    brackets = opens[opens | (raw == ord("]")) | (raw == ord("}"))]  # True: open, False: close
    return int(np.cumsum(np.where(brackets, 1, -1)).max(initial=0)) if brackets.size else 0


def loads_json(text: str | bytes, what: str = "JSON", max_depth: int = MAX_JSON_DEPTH) -> Any:
    """``json.loads`` that refuses deep nesting on the raw text first: the C parser recurses and a
    100,000-deep array would raise ``RecursionError`` (or exhaust the stack of a worker thread)."""
    import json

    if isinstance(text, (bytes, bytearray)):
        try:
            text = bytes(text).decode("utf-8")
        except UnicodeDecodeError as exc:
            raise UniactInputError(f"{what} is not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    depth = json_depth(text)
    if depth > max_depth:
        raise UniactInputError(f"{what} nests {depth} levels deep; the limit is {max_depth}")
    try:
        return json.loads(text)
    except RecursionError:  # unreachable after the depth check; kept so no path can raise it
        raise UniactInputError(f"{what} nests too deeply") from None
    except ValueError as exc:
        raise UniactInputError(f"malformed JSON in {what}: {exc}") from None
