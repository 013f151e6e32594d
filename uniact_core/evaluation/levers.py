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
from pathlib import Path
from typing import Any

from uniact_core.evaluation.metrics import format_value

#: the arms in the order they are shown (file name ``levers_<set>_<arm>*.json``)
ARMS = ("none", "guidance", "search", "both")
#: the rows of an ``eval generation`` run that no generator makes, shown once per set
REFERENCES = ("ground truth", "retrieval")


#: metric key → (column label, digits); the core names no modality: a set's columns are these
#: metrics of whichever modalities its runs scored
METRICS = {
    "r1": ("R@1 ↑", 3), "fid": ("FID ↓", 3), "bas": ("BAS ↑", 3), "bas_half_beat": ("half-beat control", 3),
    "margin": ("BAS − control ↑", 3), "root_error_m": ("root error (m) ↓", 3), "turn_r": ("turn r ↑", 3),
    "genre": ("Genre ↑", 3), "success_pct": ("tracked % ↑", 1), "pass_pct": ("pass % ↑", 1),
}  # fmt: skip
#: set → (what it is, the metrics shown of each modality it scored, in this order)
SETS: dict[str, tuple[str, tuple[str, ...]]] = {
    "walks": (("held-out procedural walks (synthesis seed 9), each generated clip tracked in physics by the "
               "path-walking tracker; tracked: path RMSE < 1 m and performed"),
              ("root_error_m", "turn_r", "success_pct", "fid")),
    "demo": ("UA-Net-mini's test split and its held-out sets (pass: the kinematic check of each held-out instruction)",
             ("r1", "bas", "bas_half_beat", "genre", "root_error_m", "pass_pct")),
    "songs": ("held-out real songs, first 10 s: Beat Align Score against the beats shifted by half a beat",
              ("bas", "bas_half_beat", "margin")),
}  # fmt: skip


def _values(run: dict, model: str) -> dict[tuple[str, str], Any]:
    """(where, metric) → value of one generator's row: per scored modality (``eval generation``),
    per held-out set, or the run's own (``bench_real_song_bas``: where is "")."""
    found: dict[tuple[str, str], Any] = {}
    for modality, table in run.get("tables", {}).items():
        for key, value in table.get(model, {}).items():
            found[(modality, key)] = value
    for name, held in run.get("held_out", {}).items():
        for key, value in held.get("rows", {}).get(model, {}).items():
            found[(name, key)] = value
    if "tables" not in run:
        for key, value in run.get("models", {}).get(model, {}).items():
            found[("", key)] = value
    return found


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
    for name, (what, metrics) in SETS.items():
        files = sorted(results.glob(f"levers_{name}_*.json"), key=lambda p: _arm_order(p, name))
        if not files:
            continue
        runs = [json.loads(path.read_text()) for path in files]
        rows: list[tuple[str, str, dict]] = []  # (generator, levers, values)
        made: set[str] = set()
        paths: dict[str, str] = {}
        for run in runs:
            config = run.get("config", run)  # the songs' runs keep their settings at the top level
            made.add(run.get("made", {}).get("commit", "?"))
            models = config.get("models", {}) if "tables" in run else run.get("models", {})
            for model, where in models.items():
                paths[model] = where.get("path", "?") if isinstance(where, dict) else where
                rows.append((model, lever(config, model), _values(run, model)))
        first = runs[0]
        for reference in REFERENCES:  # what the generators are read against
            values = _values(first, reference)
            if values:
                rows.append((reference, "-", values))
        places = list(dict.fromkeys(where for _, _, values in rows for where, _ in values))
        columns = [(where, key) for where in places for key in metrics
                   if any((where, key) in values for _, _, values in rows)]  # fmt: skip
        single = len({where for where, _ in columns}) == 1
        head = ["generator", "levers"] + [METRICS[key][0] if single else f"{where} {METRICS[key][0]}" for where, key in columns]
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * 2 + "---:|" * len(columns)]
        for model, levers, values in rows:
            cells = [format_value(values.get(column), METRICS[column[1]][1]) for column in columns]
            lines.append(f"| {model} | {levers} | " + " | ".join(cells) + " |")
        clips = first.get("cases")
        size = f" ({', '.join(f'{m} {n}' for m, n in clips.items())} clips)" if clips else ""
        generators = ", ".join(f"{m} = `{p}`" for m, p in paths.items())
        blocks += [f"**{name}**{size}: {what}; generators {generators}; commits {', '.join(sorted(made))}.", "", *lines, ""]
    return "\n".join(blocks).strip() if blocks else None
