"""Latency breakdown of the streaming pipeline (paper Table 3). Same as ``uniact bench latency``.

    .venv/bin/python bench/bench_latency.py [--model models/generator] [--instructions 50] [--chunk 1,2,4] [--json-out lat.json]

For a model trained with tokenizers outside models/, point UNIACT_MODELS at that folder.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from uniact_core.streaming.latency import bench_latency_command
from uniact_core.streaming.protocol import DEFAULT_LEAD

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=None)
    parser.add_argument("--instructions", type=int, default=50)
    parser.add_argument("--chunk", default="1,2,4")
    parser.add_argument("--json-out", type=Path, default=None)
    parser.add_argument("--lead", type=float, default=DEFAULT_LEAD)
    args = parser.parse_args()
    bench_latency_command(args.model, args.instructions, args.chunk, args.json_out, args.lead)
