"""Table 1's lever rows: one generator without and with classifier-free guidance and
verifier-guided search, side by side.

Each arm is one run's JSON in the results folder, ``levers_<set>_<arm>.json`` (``make results``
writes them): an ``uniact eval generation`` for the ``walks`` (held-out walks, tracked in
physics) and ``demo`` (UA-Net-mini's test split with its held-out paraphrases) sets, a
``bench/bench_real_song_bas.py`` for ``songs`` (held-out real songs). The lever of a row is read
from the run's own configuration, never from its file name.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

#: the arms in the order they are shown (file name ``levers_<set>_<arm>*.json``)
ARMS = ("none", "guidance", "search", "both")
#: the rows of an ``eval generation`` run that no generator makes, shown once per set
REFERENCES = ("ground truth", "retrieval")


def _mean(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, list):
        return f"{value[0]:.3f} ± {value[1]:.3f}"
    return f"{value:.3f}" if isinstance(value, float) else str(value)


def _pct(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, list):
        return f"{value[0]:.1f} ± {value[1]:.1f}"
    return f"{value:.1f}"


def _table(run: dict, modality: str, model: str, metric: str) -> Any:
    return run.get("tables", {}).get(modality, {}).get(model, {}).get(metric)


def _paraphrase(run: dict, model: str) -> Any:
    return run.get("held_out", {}).get("paraphrases", {}).get("rows", {}).get(model, {}).get("pass_pct")


def _song(run: dict, model: str, key: str) -> Any:
    return run.get("models", {}).get(model, {}).get(key)


Column = tuple[str, Callable[[dict, str], str]]
#: set → (what it is, its columns)
SETS: dict[str, tuple[str, list[Column]]] = {
    "walks": (
        ("held-out procedural walks (synthesis seed 9), each generated clip tracked in physics by the "
         "path-walking tracker; tracked: path RMSE < 1 m and performed"),
        [
            ("root error (m) ↓", lambda r, m: _mean(_table(r, "trajectory", m, "root_error_m"))),
            ("turn r ↑", lambda r, m: _mean(_table(r, "trajectory", m, "turn_r"))),
            ("tracked % ↑", lambda r, m: _pct(_table(r, "trajectory", m, "success_pct"))),
            ("FID ↓", lambda r, m: _mean(_table(r, "trajectory", m, "fid"))),
        ],
    ),
    "demo": (
        "UA-Net-mini's test split: text R@1, the held-out paraphrases' kinematic pass, music and the 10 walks",
        [
            ("text R@1 ↑", lambda r, m: _mean(_table(r, "text", m, "r1"))),
            ("paraphrase pass % ↑", lambda r, m: _pct(_paraphrase(r, m))),
            ("music BAS ↑", lambda r, m: _mean(_table(r, "music", m, "bas"))),
            ("music half-beat control", lambda r, m: _mean(_table(r, "music", m, "bas_half_beat"))),
            ("walks root error (m) ↓", lambda r, m: _mean(_table(r, "trajectory", m, "root_error_m"))),
        ],
    ),
    "songs": (
        "held-out real songs, first 10 s: Beat Align Score against the beats shifted by half a beat",
        [
            ("BAS ↑", lambda r, m: _mean(_song(r, m, "bas"))),
            ("half-beat control", lambda r, m: _mean(_song(r, m, "bas_half_beat"))),
            ("BAS − control ↑", lambda r, m: _mean(_song(r, m, "margin"))),
        ],
    ),
}


def lever(config: dict, model: str) -> str:
    """A run's levers for ``model`` as a reader reads them: the guidance weight and the search."""
    guidance = config.get("guidance")
    recorded = config.get("default_guidance", {}).get(model)
    if guidance is None and recorded:  # no --guidance: the generator's recorded default
        parts = ["recorded default guidance (" + ", ".join(f"{m} W = {w:g}" for m, w in sorted(recorded.items())) + ")"]
    else:
        parts = ["no guidance" if guidance in (None, 1) else f"guidance W = {guidance:g}"]
    if config.get("search", 1) > 1:
        horizon = config.get("search_horizon", 0.0)
        parts.append(f"search {config['search']}" + (f", {horizon:g} s horizon" if horizon else ", one chunk"))
    return " + ".join(parts)


def _arm_order(path: Path, name: str) -> tuple[int, str]:
    arm = path.stem.removeprefix(f"levers_{name}_")
    rank = next((i for i, a in enumerate(ARMS) if arm.startswith(a)), len(ARMS))
    return rank, arm


def levers_markdown(results: Path) -> str | None:
    """The lever tables of the runs in ``results`` (None: no lever run there)."""
    blocks = []
    for name, (what, columns) in SETS.items():
        runs = sorted(results.glob(f"levers_{name}_*.json"), key=lambda p: _arm_order(p, name))
        if not runs:
            continue
        rows: list[str] = []
        made: set[str] = set()
        paths: dict[str, str] = {}
        for path in runs:
            run = json.loads(path.read_text())
            config = run.get("config", run)  # the songs' runs keep their settings at the top level
            made.add(run.get("made", {}).get("commit", "?"))
            models = run.get("models") if name == "songs" else config.get("models", {})
            for model, where in models.items():
                paths[model] = where.get("path", "?") if isinstance(where, dict) else where
                cells = [fn(run, model) for _, fn in columns]
                rows.append(f"| {model} | {lever(config, model)} | " + " | ".join(cells) + " |")
        first = json.loads(runs[0].read_text())
        for reference in REFERENCES if name != "songs" else ():  # what the generators are read against
            if any(reference in table for table in first.get("tables", {}).values()):
                rows.append(f"| {reference} | - | " + " | ".join(fn(first, reference) for _, fn in columns) + " |")
        head = ["generator", "levers"] + [c for c, _ in columns]
        clips = first.get("cases")
        size = f" ({', '.join(f'{m} {n}' for m, n in clips.items())} clips)" if clips else ""
        generators = ", ".join(f"{m} = `{p}`" for m, p in paths.items())
        blocks += [f"**{name}**: {what}{size}; generators {generators}; commits {', '.join(sorted(made))}.", "",
                   "| " + " | ".join(head) + " |", "|" + "---|" * 2 + "---:|" * len(columns), *rows, ""]  # fmt: skip
    return "\n".join(blocks).strip() if blocks else None
