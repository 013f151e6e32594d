"""The figure of ``uniact bench trackers --plot``: per unseen source, how long each tracker stays
up (the share of each clip tracked before a fall, and the seconds in the table) and how often it
performs the motion — people compare trackers by looking."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np


def plot_by_source(result: dict[str, Any], path: str | os.PathLike) -> Path:
    """Two bar panels (% of the clip tracked, performed %) of ``result["by_source"]``, raw route."""
    import matplotlib

    matplotlib.use("Agg")  # no screen needed
    import matplotlib.pyplot as plt

    from uniact_core.atomic import atomic_path

    rows = [r for r in result.get("by_source", []) if r["route"] == "raw"]
    if not rows:
        from uniact_core.errors import UniactInputError

        raise UniactInputError("--plot needs the unseen setting (no unseen runs to draw)")
    trackers = [t for t in result["config"]["trackers"] if any(r["tracker"] == t for r in rows)]
    sources = sorted({r["category"] for r in rows})
    cell = {(r["tracker"], r["category"]): r for r in rows}
    fig, axes = plt.subplots(1, 2, figsize=(4 + 1.6 * len(sources), 4.2), constrained_layout=True)
    width = 0.8 / max(len(trackers), 1)
    x = np.arange(len(sources))
    for k, tracker in enumerate(trackers):
        secs = [(cell[(tracker, s)].get("tracked_pct") or 0.0) if (tracker, s) in cell else 0.0 for s in sources]
        perf = [cell[(tracker, s)]["success_rate"] or 0.0 if (tracker, s) in cell else 0.0 for s in sources]
        offset = (k - (len(trackers) - 1) / 2) * width
        axes[0].bar(x + offset, secs, width, label=tracker)
        axes[1].bar(x + offset, perf, width, label=tracker)
    axes[0].set_ylabel("% of the clip tracked before a fall (mean)")
    axes[0].set_ylim(0, 100)
    axes[1].set_ylabel("performed % (no fall, MPJPE < 8 cm)")
    axes[1].set_ylim(0, 100)
    seconds = {}
    for r in result["runs"]:
        if r["setting"] == "unseen" and r.get("reference_s") and r["tracker"] == trackers[0]:
            seconds.setdefault(r["category"], []).append(r["reference_s"])
    labels = [f"{s}\n({len(seconds.get(s, []))} × {np.mean(seconds.get(s, [0])):.0f} s)" for s in sources]
    for ax in axes:
        ax.set_xticks(x, labels, rotation=20, ha="right")
        ax.grid(axis="y", alpha=0.3)
    axes[1].legend(fontsize=8, loc="upper right")
    cfg = result["config"]
    fig.suptitle(f"Trackers on unseen motion (physics {cfg.get('physics_hz', 200):g} Hz"
                 + (", roots fed" if cfg.get("feed_root") else ", joints only") + ")", fontsize=10)  # fmt: skip
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    return path
