"""``docs/RESULTS.md``: the three tables of ``make results``, stamped with machine and commit, each
followed by the paper's numbers and whether our rows are ordered as the paper's are.

Absolute values are not comparable — our evaluator's features are unit vectors (distances in
[0, 2]), the benchmark is procedural, the paper's Table 2 units are not stated — so the comparison
is of *orderings*: for each metric, does the full model beat its ablation (or the raw tracker its
FSQ route) in the direction the paper reports?
"""

from __future__ import annotations

import json
from pathlib import Path

from uniact_core.atomic import write_text_atomic
from uniact_core.evaluation.levers import levers_markdown
from uniact_core.provenance import commit, machine

# Paper Table 1: FID, Diversity, MM-Dist, R@1, R@2, R@3 (%), root error (m), Genre, success (%).
T1_METRICS = ("fid", "diversity", "mm_dist", "r1", "r2", "r3", "root_error_m", "genre", "success_pct")
T1_LOWER_BETTER = {"fid", "mm_dist", "root_error_m"}
# The paper's rows come from the plugins they describe: each modality's Table 1 rows
# (``ModalityTokenizer.paper_table1``), the Table 2 rows of the tracker that has them
# (``register(..., paper_table2=...)``).
#: our ``--model`` / ``--variant`` names (Makefile ``results``) → the paper's row names
ABLATIONS = {"0.25x codes": "Ours (0.25× codes)", "downsample 4": "Ours (2× downsamp.)"}
LEVERS = "levers_*.json"  # the lever section's runs (uniact_core.evaluation.levers)
T2_SETTINGS = ("low_quality", "unseen", "reconstruction")
T2_METRICS = (("mpjpe_cm", False), ("body_vel_err_cm_s", False), ("success_rate", True))  # (key, higher is better)


def paper_table1(registry=None) -> dict[str, dict[str, tuple]]:
    """The paper's Table 1 rows by modality, in the paper's order, as the modalities declare them."""
    from uniact_core.plugins import get_registry

    registry = registry or get_registry()
    tokenizers = sorted((e.tokenizer for e in registry.modalities.values() if e.tokenizer.paper_table1),
                        key=lambda t: (t.paper_table1_position, t.name))  # fmt: skip
    return {t.name: dict(t.paper_table1) for t in tokenizers}


def paper_table2(registry=None) -> tuple[str | None, dict[str, tuple[str, tuple]]]:
    """``(tracker, {route: (paper row, values)})`` of the tracker registered with the paper's Table 2."""
    from uniact_core.plugins import get_registry

    registry = registry or get_registry()
    entry = next((e for e in registry.trackers.values() if e.paper_table2), None)
    return (entry.name, dict(entry.paper_table2)) if entry is not None else (None, {})


def _fmt(value) -> str:
    return "–" if value is None else f"{value:.3g}" if abs(value) < 10 else f"{value:.1f}"


def _agreement(ours_a: list, ours_b: list, paper_a: tuple, paper_b: tuple, higher_better: list[bool],
               spread: list[float] | None = None) -> str:
    """Table cells, metric by metric: is row a better than row b in ours exactly when it is in the
    paper's (:func:`_mark`)? ``–`` where either side has no value."""
    marks = []
    for k, higher in enumerate(higher_better):
        if None in (ours_a[k], ours_b[k], paper_a[k], paper_b[k]):
            marks.append("–")
            continue
        sign = 1 if higher else -1
        marks.append(_mark(sign * (ours_a[k] - ours_b[k]), sign * (paper_a[k] - paper_b[k]), spread[k] if spread else 0.0))
    return " | ".join(marks)


def _mark(ours_diff: float, paper_diff: float, ours_interval: float = 0.0) -> str:
    """✓ when our difference has the paper's sign, ✗ when it has the other, = when either is a
    tie, ≈ when ours lies within the two rows' 95 % intervals (they overlap)."""
    if abs(paper_diff) < 1e-9 or abs(ours_diff) < 1e-9:
        return "="
    if abs(ours_diff) <= ours_interval:
        return "≈"
    return "✓" if (ours_diff > 0) == (paper_diff > 0) else "✗"


def generation_setup(generation: dict) -> str:
    cfg = generation["config"]
    models = ", ".join(f"**{name}** = `{path}`" for name, path in cfg["models"].items())
    sizes = ", ".join(f"{m} {n}" for m, n in generation.get("cases", {}).items())
    tracker = cfg.get("tracker")
    if isinstance(tracker, dict):  # per modality: "" is every other modality's
        tracker = ", ".join(f"{m or 'the rest'}: {t}" for m, t in sorted(tracker.items(), key=lambda kv: kv[0] or "~"))
    tracked = f"; success through the `{tracker}` tracker in MuJoCo" if tracker else ""
    return (f"Generators: {models}. Test clips per modality: {sizes or '?'} (at most {cfg['clips']}); "
            f"{cfg['seconds']:g} s music/trajectory conditions; {cfg['replications']} replications of the random "
            f"batches (mean ± 95 % interval); seed {cfg['seed']}{tracked}.")


def table1_comparison(generation: dict, registry=None) -> str:
    """Paper Table 1 beside ours, and per metric whether the full model vs each ablation is ordered as in the paper."""
    lines = ["### Against the paper's Table 1", "",
             ("Paper rows as printed (R@k and success in %); ours scaled the same way. Agreement: ✓ our full "
             "model is better than the ablation in the metric exactly when the paper's is (Diversity: higher "
             "counted better, as the paper's ↑), ✗ the opposite, = a tie, ≈ our two rows' 95 % intervals "
             "overlap (metrics with an interval only: Diversity, R@k)."), ""]  # fmt: skip
    head = ["modality", "row", "FID ↓", "Div. ↑", "MM-Dist ↓", "R@1 ↑", "R@2 ↑", "R@3 ↑", "root err. ↓", "Genre ↑", "success ↑"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    agreement = []
    for modality, paper_rows in paper_table1(registry).items():
        ours_rows = generation.get("tables", {}).get(modality, {})
        for name, values in paper_rows.items():
            lines.append(f"| {modality} | paper: {name} | " + " | ".join(_fmt(v) for v in values) + " |")
        for name, row in ours_rows.items():
            values = [_ours_t1(row, m) for m in T1_METRICS]
            lines.append(f"| {modality} | ours: {name} | " + " | ".join(_fmt(v) for v in values) + " |")
        if "ours" not in ours_rows:
            continue
        full = ours_rows["ours"]
        for ours_name, paper_name in ABLATIONS.items():
            if ours_name not in ours_rows:
                continue
            ablation = ours_rows[ours_name]
            spread = [(_ours_t1(full, m, 1) or 0.0) + (_ours_t1(ablation, m, 1) or 0.0) for m in T1_METRICS]
            cells = _agreement([_ours_t1(full, m) for m in T1_METRICS], [_ours_t1(ablation, m) for m in T1_METRICS],
                               paper_rows["Ours"], paper_rows[paper_name], [m not in T1_LOWER_BETTER for m in T1_METRICS], spread)  # fmt: skip
            agreement.append(f"| {modality} | ours vs {ours_name} | {cells} |")
    if agreement:
        lines += ["", "| modality | comparison | " + " | ".join(head[2:]) + " |", "|" + "---|" * len(head)] + agreement
    models = generation.get("config", {}).get("models", {})
    lines += _missing_ablations([name for name in ABLATIONS if name not in models], "generators")
    return "\n".join(lines)


def _missing_ablations(missing: list[str], what: str) -> list[str]:
    """A line saying which of our ablation rows the table lacks, so an absent row is not read as a tie."""
    if not missing:
        return []
    names = ", ".join(repr(m) for m in missing)
    return ["", f"_No row of ours for the ablation {what} {names}: not trained (`make ablations`, then `make results`)._"]


def _ours_t1(row: dict, metric: str, part: int = 0) -> float | None:
    """A metric of one of our rows, in the paper's units; ``part`` 1: its 95 % interval (0 if it has none)."""
    value = row.get(metric)
    if value is None:
        return None
    if isinstance(value, list):
        value = value[part]
    elif part == 1:
        return 0.0
    return value * 100 if metric in ("r1", "r2", "r3") else value


def table2_comparison(tracking: dict, registry=None) -> str:
    """Paper Table 2 beside our rows of the tracker it reports (the one registered with its rows);
    agreement of the FSQ vs raw and full vs ablation orderings."""
    tracker, paper = paper_table2(registry)
    ours = {row["route"]: row for row in tracking.get("table", []) if row["tracker"] == tracker}
    routes = {route: name for route, (name, _) in paper.items()}
    printed = {route: values for route, (_, values) in paper.items()}
    paper_tracker = routes.get("raw")  # how the paper names the tracker itself; ours by its name
    head = ["row"] + [f"({c}) {m}" for c in "abc" for m in ("MPJPE ↓", "vel. err. ↓", "Suc. % ↑")]
    lines = ["### Against the paper's Table 2", "",
             ("Paper rows as printed (units not stated there); ours: MPJPE cm, body velocity error cm/s, success %. "
             "(a) low-quality references, (b) unseen motion, (c) reconstruction. Agreement as for Table 1."), "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]  # fmt: skip
    ours_values = {}
    for route, row in ours.items():
        ours_values[route] = [row.get(s, {}).get(m) for s in T2_SETTINGS for m, _ in T2_METRICS]
    for route, name in routes.items():
        lines.append(f"| paper: {name} | " + " | ".join(_fmt(v) for v in printed[route]) + " |")
    for route, name in routes.items():
        if route in ours_values:
            label = name.replace(paper_tracker, tracker) if paper_tracker and tracker else name
            lines.append(f"| ours: {label} | " + " | ".join(_fmt(v) for v in ours_values[route]) + " |")
    pairs = [("fsq", "raw", "FSQ vs raw")] + [("fsq", f"fsq:{name}", f"FSQ vs {name}") for name in ABLATIONS]
    higher = [h for _ in T2_SETTINGS for _, h in T2_METRICS]
    agreement = [f"| {label} | {_agreement(ours_values[a], ours_values[b], printed[a], printed[b], higher)} |"
                 for a, b, label in pairs if a in ours_values and b in ours_values and a in printed and b in printed]  # fmt: skip
    if agreement:
        lines += ["", "| comparison | " + " | ".join(head[1:]) + " |", "|" + "---|" * len(head)] + agreement
    lines += _missing_ablations([name for name in ABLATIONS if f"fsq:{name}" not in ours], "tokenizers")
    return "\n".join(lines)


def kept_sections(report: Path) -> dict[str, str]:
    """``## title`` → the body of that section in an existing report (its own "computed at" stamp
    included), for :func:`write_report`'s ``keep``."""
    if not report.is_file():
        return {}
    sections = {}
    for chunk in ("\n" + report.read_text()).split("\n## ")[1:]:
        title, _, body = chunk.partition("\n")
        if "_not produced:" not in body:
            sections[title.strip()] = body.strip("\n")
    return sections


def write_report(results: Path, out: Path, keep: bool = False) -> None:
    """Assemble the report at ``out`` from the files in ``results``. With ``keep``, a section whose
    files are missing is kept as ``out`` has it (with the stamp of the commit that computed it), so
    one table can be re-run without the others' inputs."""
    previous = kept_sections(out) if keep else {}
    parts = [
        "# Results",
        "",
        (f"Made by `make results`; assembled on {machine()}, commit {commit()}. Dataset: UA-Net-mini `demo`, seed 0 "
        "(our procedural benchmark, not the paper's UA-Net: compare trends, not absolute numbers)."),
        "",
    ]
    sections = (
        ("Table 1 analog: multimodal generation", "generation.md", "generation.json", table1_comparison),
        ("Table 1, 64 more UA-Net-mini walks (trajectory, synthesis seed 9)", "generation_walks.md", "generation_walks.json", None),
        ("Table 1, UA-Net-mini walks through a path-walking tracker (trajectory)", "generation_walks_tracked.md",
         "generation_walks_tracked.json", None),
        ("Table 1, held-out real walks (trajectory)", "generation_real.md", "generation_real.json", None),
        ("Table 1, held-out real songs (Beat Align Score)", None, "bas_real.json", None),
        ("Table 1, the generator's levers: guidance and search", None, LEVERS, None),
        ("Table 2 analog: tracking with and without FSQ", "tracking.md", "tracking.json", table2_comparison),
        ("Table 3 analog: latency", None, "latency.json", None),
    )
    for title, md, js, compare in sections:
        parts += [f"## {title}", ""]
        if js is LEVERS:  # many runs, one per arm (levers.py)
            text = levers_markdown(results)
            if text is None and title in previous:
                text = previous[title]
            parts += [text or f"_not produced: no `{results}/levers_*.json`_", ""]
            continue
        produced = (results / md).is_file() if md else (results / js).is_file()
        if not produced and title in previous:
            parts += [previous[title], ""]
            continue
        data = json.loads((results / js).read_text()) if (results / js).is_file() else None
        made = (data or {}).get("made")
        if made:
            parts += [f"_Computed at commit {made['commit']}, {made['date']}, on {made['machine']}._", ""]
        if md and md.startswith("generation") and data is not None:  # which models, clips and tracker
            parts += [generation_setup(data), ""]
        if md and (results / md).is_file():
            text = (results / md).read_text().strip()
            if text.startswith("## "):  # the section has its own title
                text = text.split("\n", 1)[1].strip()
            parts.append(text)
        elif md is None and data is not None:
            parts.append(data["markdown"])
        else:
            parts.append(f"_not produced: `{results / (md or js)}` is missing_")
        if compare is not None and data is not None:
            parts += ["", compare(data)]
        parts.append("")
    write_text_atomic(out, "\n".join(parts))
