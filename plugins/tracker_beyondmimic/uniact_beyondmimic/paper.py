"""The paper's Table 2 (BeyondMimic tracking, with and without the FSQ route), as printed there,
that ``uniact eval report`` shows beside our rows of the ``beyondmimic`` tracker."""

from __future__ import annotations

#: Our route → (the paper's row, its (MPJPE, velocity error, success %) for (a) low-quality
#: references, (b) unseen motion, (c) reconstruction). Units are not stated in the paper.
PAPER_TABLE2 = {
    "fsq": ("BeyondMimic+FSQ", (36.10, 52.62, 95.4, 45.61, 31.60, 95.2, 14.48, 22.06, 100.0)),
    "fsq:0.25x codes": ("BeyondMimic+FSQ (0.25× codes)", (50.90, 61.99, 90.5, 51.33, 37.49, 91.0, 23.32, 25.02, 100.0)),
    "fsq:downsample 4": ("BeyondMimic+FSQ (2× downsampled)", (46.19, 60.29, 88.4, 57.78, 37.44, 87.2, 20.07, 23.10, 100.0)),
    "raw": ("BeyondMimic", (68.34, 66.86, 76.2, 48.93, 37.35, 90.5, 12.59, 19.99, 100.0)),
}
