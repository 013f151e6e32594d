"""``docs/RESULTS.md``: the three tables of ``make results``, stamped with machine and commit."""

from __future__ import annotations

import json
import os
import platform
import subprocess
from pathlib import Path

from uniact_core.atomic import write_text_atomic


def machine() -> str:
    import torch

    cpu = platform.processor() or platform.machine()
    cpuinfo = Path("/proc/cpuinfo")  # Linux only; elsewhere platform's name is all we have
    if cpuinfo.is_file():
        names = [line.split(":", 1)[1].strip() for line in cpuinfo.read_text().splitlines() if line.startswith("model name")]
        cpu = names[0] if names else cpu
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, torch {torch.__version__}, no GPU used"


def commit() -> str:
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True).stdout.strip()
        return rev + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def write_report(results: Path, out: Path) -> None:
    parts = [
        "# Results",
        "",
        f"Made by `make results` on {machine()}, commit {commit()}. Dataset: UA-Net-mini `demo`, seed 0 "
        "(our procedural benchmark, not the paper's UA-Net: compare trends, not absolute numbers).",
        "",
    ]
    sections = (
        ("Table 1 analog: multimodal generation", "generation.md", None),
        ("Table 2 analog: tracking with and without FSQ", "tracking.md", None),
        ("Table 3 analog: latency", None, "latency.json"),
    )
    for title, md, js in sections:
        parts += [f"## {title}", ""]
        if md and (results / md).is_file():
            parts.append((results / md).read_text().strip())
        elif js and (results / js).is_file():
            parts.append(json.loads((results / js).read_text())["markdown"])
        else:
            parts.append(f"_not produced: `{results / (md or js)}` is missing_")
        parts.append("")
    write_text_atomic(out, "\n".join(parts))
