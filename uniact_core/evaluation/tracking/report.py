"""The tracking benchmark's result as markdown: the Table 2 analog, the unseen motion by source,
the noise-scale breakdown and the per-category sweep."""

from __future__ import annotations

from typing import Any

from uniact_core.evaluation.tracking.references import SETTINGS, categories_of_plugins
from uniact_core.evaluation.tracking.runs import performed_limit
from uniact_core.evaluation.tracking.table import method_name

SETTING_TITLES = {
    "low_quality": "Low-quality reference motions",
    "unseen": "Unseen motions",
    "reconstruction": "Reconstruction",
}


def _f(value, digits: int = 2) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def _cells(s: dict) -> list[str]:
    if not s or not s.get("n"):
        return ["–"] * 5
    return [_f(s["mpjpe_cm"]), _f(s["joint_vel_err_rad_s"]), _f(s["body_vel_err_cm_s"], 1), _f(s["success_rate"], 1),
            _f(s.get("no_fall_rate"), 1)]  # fmt: skip


def _name(row: dict) -> str:
    return method_name(row["tracker"], row["route"])


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(row) + " |" for row in rows] + [""]


METRIC_HEADER = ["MPJPE cm ↓", "vel. rad/s ↓", "vel. cm/s ↓", "Suc. % ↑", "no fall % ↑"]


def markdown(result: dict[str, Any]) -> str:
    """The Table 2 analog, the noise-scale breakdown and the per-category sweep as markdown."""
    cfg = result["config"]
    settings = [s for s in SETTINGS if s in cfg["settings"]]
    if cfg["fsq"]:
        tok = f"tokenizer `{cfg['tokenizer']}` ({cfg['codebook_size']} codes, {cfg['downsample']}× downsampled)"
        for name, v in cfg.get("variants", {}).items():
            tok += f"; {name}: `{v['tokenizer']}` ({v['codebook_size']} codes, {v['downsample']}× downsampled)"
    else:
        tok = "no tokenizer (raw references only)"
    out = ["## Motion tracking with discrete motion representation (Table 2 analog)", ""]
    out += [
        (f"Data `{cfg['data']}`, {cfg['clips']} clips per category, {cfg['seconds']:g} s each, seed {cfg['seed']}; "
        f"{tok}. MPJPE (cm; FK of 30 bodies, root-relative, each in its pelvis frame), joint velocity error "
        "(rad/s), body velocity error (cm/s; the same root-relative bodies), all against the clean reference "
        "over the frames before a fall; success = the motion was performed: no fall **and** MPJPE against "
        f"the clean reference < {cfg.get('performed_mpjpe_cm', performed_limit()):g} cm; no fall alone beside it."),
        "",
    ]  # fmt: skip
    scales = [s for s in cfg["noise_scales"] if s > 0]
    sources = (("holosoma dance pieces", cfg["unseen_dance"]), (f"held-out clips of `{cfg['unseen_dir']}`", cfg["unseen_dir"]))
    unseen = [name for name, used in sources if used]
    notes = {
        "low_quality": f"{cfg['split']} clips + noise ×" + ", ×".join(f"{s:g}" for s in scales) if scales else "none",
        "unseen": " + ".join(unseen) or "none",
        "reconstruction": f"{cfg['train_split']} clips, clean",
    }
    letters = dict(zip(settings, "abc"))
    for s in settings:
        n = max((row[s]["n"] for row in result["table"]), default=0)
        out.append(f"- ({letters[s]}) {SETTING_TITLES[s]}: {notes[s]}; {n} runs per row")
    out.append("")
    header = ["Method"] + [f"({letters[s]}) {m}" for s in settings for m in METRIC_HEADER]
    out += _table(header, [[row["method"], *(cell for s in settings for cell in _cells(row[s]))] for row in result["table"]])
    judge = f"Judge: physics {cfg.get('physics_hz', 200.0):g} Hz" + (", every controller in a process of its own" if cfg.get("isolate") else "")
    judge += "; references with a root are fed with it." if cfg.get("feed_root") else "; references fed as joints only."
    out += [judge, ""]
    void = [(row["method"], s, row[s]["tampered"], row[s]["n"]) for row in result["table"] for s in settings if row[s].get("tampered")]
    if void:
        out += ["**tampered** (the tracker changed the judge's simulation; void, never a success): "
                + "; ".join(f"{m}: {t} of {n} runs in ({letters[s]})" for m, s, t, n in void), ""]  # fmt: skip
    if result.get("by_source"):
        out += ["### Unseen motion by source", ""]
        rank = {t: i for i, t in enumerate(cfg["trackers"])}
        route = {r: i for i, r in enumerate(cfg["routes"])}
        rows = sorted(result["by_source"], key=lambda r: (r["category"], rank[r["tracker"]], route[r["route"]]))
        out += _table(
            ["Source", "Method", "n", "no fall % ↑", "performed % ↑", "tracked s ↑", "tracked % of the clip ↑", "MPJPE cm ↓", "tampered"],
            [[s["category"], _name(s), str(s["n"]), _f(s["no_fall_rate"], 1), _f(s["success_rate"], 1),
              _f(s["tracked_s"], 1), _f(s.get("tracked_pct"), 1), _f(s["mpjpe_cm"]), str(s["tampered"])] for s in rows],
        )  # fmt: skip
    if result["by_scale"]:
        out += ["### By noise scale (all categories)", ""]
        rank = {t: i for i, t in enumerate(cfg["trackers"])}
        route = {r: i for i, r in enumerate(cfg["routes"])}
        rows = sorted(result["by_scale"], key=lambda r: (rank[r["tracker"]], route[r["route"]], r["noise_scale"]))
        out += _table(
            ["Method", "noise", "n", *METRIC_HEADER, "falls"],
            [[_name(s), f"×{s['noise_scale']:g}", str(s["n"]), *_cells(s), str(s["falls"])] for s in rows],
        )
        out += ["### Sweep: tracker × category × noise × route", ""]
        order = {c: i for i, c in enumerate(categories_of_plugins())}
        rows = sorted(
            result["sweep"],
            key=lambda r: (rank[r["tracker"]], order.get(r["category"], 9), r["noise_scale"], route[r["route"]]),
        )
        out += _table(
            ["Tracker", "route", "category", "noise", "n", *METRIC_HEADER, "falls"],
            [[s["tracker"], s["route"], s["category"], f"×{s['noise_scale']:g}", str(s["n"]), *_cells(s),
              str(s["falls"])] for s in rows],
        )  # fmt: skip
    return "\n".join(out)
