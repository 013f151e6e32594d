"""The Table 2 analog as data: :func:`tracking_table` runs every tracker on every reference of the
chosen settings and routes, and summarizes the runs per method and setting, per noise scale, per
category and per unseen source (JSON-serialisable; :mod:`.report` renders it)."""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from uniact_core.evaluation.tracking.references import (
    SETTINGS,
    Reference,
    categories_of_plugins,
    corrupt,
    dataset_references,
    seed_sequence,
    through_fsq,
    unseen_references,
)
from uniact_core.evaluation.tracking.runs import execute, judged_tracker, performed_limit
from uniact_core.provenance import provenance
from uniact_core.resume import ResumableRun

METRICS = ("mpjpe_cm", "joint_vel_err_rad_s", "body_vel_err_cm_s")


def _mean(values: Iterable[float]) -> float | None:
    values = list(values)
    return float(np.mean(values)) if values else None


def summarize(runs: list[dict]) -> dict[str, Any]:
    n = len(runs)
    honest = [r for r in runs if not r.get("tampered")]
    return {
        "n": n,
        "success_rate": 100.0 * sum(r["success"] for r in runs) / n if n else None,
        "no_fall_rate": 100.0 * sum(not r["fell"] for r in runs) / n if n else None,
        "falls": sum(r["fell"] for r in runs),
        "tampered": n - len(honest),
        "tracked_s": _mean(r.get("tracked_s", 0.0) for r in runs),
        "tracked_pct": _mean(100.0 * r["tracked_s"] / r["reference_s"] for r in runs if r.get("reference_s")),
        **{k: _mean(r[k] for r in honest) for k in METRICS},
    }


def _group(runs: list[dict], keys: Sequence[str]) -> list[dict]:
    cells: dict[tuple, list[dict]] = {}
    for r in runs:
        cells.setdefault(tuple(r[k] for k in keys), []).append(r)
    return [{**dict(zip(keys, key)), **summarize(group)} for key, group in cells.items()]


def method_name(tracker: str, route: str) -> str:
    """``raw`` → the tracker; ``fsq`` → ``TRACKER + FSQ``; ``fsq:NAME`` → ``TRACKER + FSQ (NAME)``."""
    if route == "raw":
        return tracker
    variant = route.partition(":")[2]
    return f"{tracker} + FSQ" + (f" ({variant})" if variant else "")


def tracking_table(
    data: str | os.PathLike,
    trackers: Sequence[str],
    *,
    noise_scales: Sequence[float] = (0, 1, 2, 4, 8),
    fsq: bool = True,
    tokenizer=None,
    variants: dict[str, str | os.PathLike] | None = None,
    split: str = "test",
    train_split: str = "train",
    clips: int = 20,
    seconds: float = 10.0,
    unseen_dir: str | os.PathLike | None = None,
    unseen_dance: bool = True,
    unseen_clips: int | None = None,
    settings: Sequence[str] = SETTINGS,
    categories: Sequence[str] | None = None,
    workers: int = 2,
    seed: int = 0,
    tracker_options: dict[str, dict] | None = None,
    progress: bool | Callable[[int, int], None] = False,
    resume: bool = True,
    feed_root: bool = False,
    whole_dance: bool = False,
    physics_hz: float = 200.0,
    isolate: bool = False,
) -> dict[str, Any]:
    """Run every tracker on every reference of the chosen settings, raw and (with ``fsq``)
    through the motion tokenizer; returns ``{"config", "units", "table", "by_scale", "sweep",
    "runs"}`` (JSON-serialisable; render with :func:`~uniact_core.evaluation.tracking.report.markdown`).

    ``tokenizer``: a motion tokenizer, a checkpoint folder, or None for the registered motion
    target's default checkpoint (:meth:`~uniact_core.plugins.Registry.target`).
    ``categories``: the dataset clip kinds of the references (default: the plugins' evaluation categories).
    ``variants``: more motion tokenizers (name → checkpoint folder, e.g. the Table 2 ablations), each
    one more route ``fsq:NAME``, shown as ``TRACKER + FSQ (NAME)``.
    ``progress``: True for a rich progress bar, or a callback ``(done, total)``.
    ``resume``: keep every finished run (:class:`~uniact_core.resume.ResumableRun`), so the same
    call after an interruption only runs the rest.
    ``feed_root``: references that have a root (the real corpus, UA-Net-mini walks) are fed with it
    (a general tracker reads its velocity, height and lean); otherwise joints only, as a generator
    streams them. ``whole_dance``: the 131.5 s holosoma dance once more, uncut, without its root.
    ``physics_hz`` and ``isolate``: the judge's physics rate and whether each controller runs in a
    process of its own (:mod:`uniact_core.sim.isolation`). A run whose tracker changes the judge's
    simulation gets the verdict ``tampered`` (never a success).
    """
    from uniact_core.errors import UniactInputError

    unknown = set(settings) - set(SETTINGS)
    if unknown:
        raise UniactInputError(f"unknown settings {sorted(unknown)}; choose from {', '.join(SETTINGS)}")
    categories = categories_of_plugins() if categories is None else tuple(categories)
    trackers = list(trackers)
    if not trackers:
        raise UniactInputError("no trackers given")
    tracker_options = tracker_options or {}
    judge = {"physics_hz": float(physics_hz), "isolate": bool(isolate)}
    for name in trackers:  # fail fast (unknown name, missing policy or wheel) before any work
        judged_tracker(name, tracker_options.get(name), judge)
    tok = None
    tokenizers: dict[str, Any] = {}  # route → tokenizer
    if fsq:
        from uniact_core.plugins import get_registry
        from uniact_core.tokenizer import ModalityTokenizer

        # the motion target's tokenizer from the registry (the core imports no plugin)
        default = get_registry().target()
        if isinstance(tokenizer, ModalityTokenizer):
            tok = tokenizer
        else:
            tok = default if tokenizer is None else default.at(tokenizer)
        tokenizers["fsq"] = tok
        tokenizers.update({f"fsq:{name}": default.at(path) for name, path in (variants or {}).items()})
    elif variants:
        raise UniactInputError("tokenizer variants need the FSQ route (fsq=True / --fsq)")
    for route_tok in tokenizers.values():
        route_tok.loaded  # noqa: B018  (raises MissingCheckpointError with the training command)
    routes = ["raw", *tokenizers]

    # (reference, noise scale) pairs, then what each route feeds the trackers
    refs: list[tuple[Reference, float]] = []
    if "low_quality" in settings:
        for ref in dataset_references(data, "low_quality", split, clips, seconds, seed, categories):
            refs += [(ref, float(s)) for s in noise_scales]
    if "unseen" in settings:
        refs += [(r, 0.0) for r in unseen_references(seconds, unseen_dir, unseen_dance, unseen_clips, feed_root)]
        if whole_dance:
            from uniact_core.sim.references import holosoma_dance_clip

            # at its own 50 fps: a 30 fps round trip blurs its fastest moves (TWIST2 fell at 29.5 s on
            # the round trip and stayed up on the original)
            refs.append((Reference("unseen", "holosoma-dance-whole", "dance-whole", holosoma_dance_clip()), 0.0))
    if "reconstruction" in settings:
        train = dataset_references(data, "reconstruction", train_split, clips, seconds, seed, categories)
        refs += [(r, 0.0) for r in train]

    tasks, meta = [], []
    for ref, scale in refs:
        noisy = corrupt(ref.clean, scale, seed, ref.clip_id)
        fed = {"raw": noisy} | {route: through_fsq(t, noisy) for route, t in tokenizers.items()}
        run_seed = int(seed_sequence(seed, "run", ref.clip_id).generate_state(1)[0] % (2**31))
        root = None
        if feed_root and ref.clean.root_pos is not None and ref.clean.root_quat is not None:
            root = (ref.clean.root_pos, ref.clean.root_quat)  # the tokenizer carries joints only: every route keeps it
        for name in trackers:
            for route in routes:
                options = tracker_options.get(name)
                clip = fed[route]
                tasks.append((name, options, (clip.dof_pos, clip.fps), (ref.clean.dof_pos, ref.clean.fps), ref.category,
                              run_seed, root if clip.fps == ref.clean.fps else None, judge))  # fmt: skip
                meta.append({"tracker": name, "route": route, "setting": ref.setting, "category": ref.category,
                             "noise_scale": scale, "clip": ref.clip_id})  # fmt: skip

    config = {
        "data": str(data), "trackers": trackers, "noise_scales": [float(s) for s in noise_scales], "fsq": fsq,
        "tokenizer": str(tok.checkpoint) if tok is not None else None,
        "codebook_size": tok.codebook_size if tok is not None else None,
        "downsample": tok.downsample if tok is not None else None,
        "routes": routes,
        "variants": {route.partition(":")[2]: {"tokenizer": str(t.checkpoint), "codebook_size": t.codebook_size,
                                               "downsample": t.downsample}
                     for route, t in tokenizers.items() if route != "fsq"},
        "split": split, "train_split": train_split, "clips": clips, "seconds": seconds,
        "unseen_dir": str(unseen_dir) if unseen_dir else None, "unseen_dance": unseen_dance,
        "unseen_clips": unseen_clips, "settings": list(settings), "categories": list(categories), "seed": seed,
        "performed_mpjpe_cm": performed_limit(), "feed_root": feed_root, "whole_dance": whole_dance,
        "physics_hz": float(physics_hz), "isolate": bool(isolate),
    }  # fmt: skip
    inputs = hashlib.sha256()  # the references themselves: a re-made dataset never reuses old runs
    for name, options, (fed_dof, _), (clean_dof, _), category, run_seed, root, _ in tasks:
        inputs.update(json.dumps([name, options, category, run_seed], sort_keys=True).encode())
        inputs.update(np.ascontiguousarray(fed_dof).tobytes() + np.ascontiguousarray(clean_dof).tobytes())
        for array in root or ():
            inputs.update(np.ascontiguousarray(array).tobytes())
    identity = {**config, "inputs": inputs.hexdigest(), "tracker_options": tracker_options,
                "tracker_weights": {t: judged_tracker(t, tracker_options.get(t), judge).weights() for t in trackers}}  # fmt: skip
    run = ResumableRun("eval-tracking", identity, keep=resume)
    runs = [dict(m, **r) for m, r in zip(meta, execute(tasks, workers, progress, run))]
    run.finish()
    lq = [r for r in runs if r["setting"] == "low_quality"]
    table = []
    for name in trackers:
        for route in routes:
            row: dict[str, Any] = {"tracker": name, "route": route, "method": method_name(name, route)}
            for setting in settings:
                mine = [r for r in runs if r["tracker"] == name and r["route"] == route and r["setting"] == setting]
                if setting == "low_quality":
                    mine = [r for r in mine if r["noise_scale"] > 0]
                row[setting] = summarize(mine)
            table.append(row)
    return {
        "config": config,
        "made": provenance(),
        "units": {"mpjpe_cm": "cm", "joint_vel_err_rad_s": "rad/s", "body_vel_err_cm_s": "cm/s", "success_rate": "%"},
        "table": table,
        "by_scale": _group(lq, ("tracker", "route", "noise_scale")),
        "sweep": _group(lq, ("tracker", "route", "category", "noise_scale")),
        "by_source": _group([r for r in runs if r["setting"] == "unseen"], ("tracker", "route", "category")),
        "runs": runs,
    }
