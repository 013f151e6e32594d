"""One judged run of the tracking benchmark and running many: the judged tracker per process,
the metrics of a run against its clean reference, the ``tampered`` verdict, and the resumable
execution of every task in-process or in spawned workers with a progress bar or log lines."""

from __future__ import annotations

import json
import os
import sys
from typing import Any

from uniact_core.motion import MotionClip
from uniact_core.resume import ResumableRun

_TRACKERS: dict[str, Any] = {}


def judged_tracker(name: str, options: dict | None, judge: dict | None = None):
    """The judged tracker, one per (name, options, judge settings) and process. ``judge``:
    ``{"physics_hz": Hz, "isolate": bool}``. ``NAME@LABEL`` is tracker ``NAME`` shown as its own
    row (e.g. ``beyondmimic@v3`` with another ``policy`` option)."""
    judge = judge or {}
    key = json.dumps([name, options or {}, judge], sort_keys=True)
    if key not in _TRACKERS:
        from uniact_core.plugins import get_registry
        from uniact_core.sim.g1 import PHYSICS_HZ, SimConfig

        config = SimConfig(physics_hz=float(judge.get("physics_hz", PHYSICS_HZ)))
        registered = name.partition("@")[0]
        _TRACKERS[key] = get_registry().tracker(registered, config, isolate=bool(judge.get("isolate")), **(options or {}))
    return _TRACKERS[key]


def performed_limit() -> float:
    """:data:`uniact_core.sim.metrics.PERFORMED_MPJPE_CM`, the MPJPE (cm) below which a run that did not fall succeeded."""
    from uniact_core.sim.metrics import PERFORMED_MPJPE_CM  # lazy: MuJoCo stays out of CLI start-up

    return PERFORMED_MPJPE_CM


def _worker_init() -> None:
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = "1"


def measure(result, clean: MotionClip, category: str) -> dict[str, Any]:
    """Metrics of one tracked run against the clean reference (both at the control rate)."""
    from uniact_core.sim.metrics import metrics, performed
    from uniact_core.tracker import TrackResult

    n = min(len(result.dof_pos), clean.num_frames)
    result = TrackResult(result.dof_pos[:n], result.root_pos[:n], result.root_quat[:n], result.joint_error[:n],
                         result.fell, result.fall_step, result.info)  # fmt: skip
    m = metrics(result, MotionClip(clean.dof_pos[:n], clean.fps))
    mpjpe_cm = float(m["mpjpe_cm"])
    return {
        "frames": int(n),
        "tracked_s": float(n / clean.fps),
        "reference_s": float(clean.num_frames / clean.fps),
        "tampered": False,
        "fell": bool(result.fell),
        "no_fall": not result.fell,
        "fall_time_s": float((result.fall_step + 1) / clean.fps) if result.fell else -1.0,
        "success": performed(result.fell, mpjpe_cm),
        "mpjpe_cm": mpjpe_cm,
        "joint_vel_err_rad_s": float(m["joint_vel_error"].mean()),
        "body_vel_err_cm_s": m["body_vel_error_cm_s"],
        "joint_error_rad": float(m["joint_error"].mean()),
    }


def tampered_run(message: str) -> dict[str, Any]:
    """The verdict on a run whose tracker changed the judge's simulation: void, never a success."""
    return {"frames": 0, "tracked_s": 0.0, "reference_s": None, "tampered": True, "tamper": message, "fell": True, "no_fall": False,
            "fall_time_s": 0.0, "success": False, "mpjpe_cm": None, "joint_vel_err_rad_s": None,
            "body_vel_err_cm_s": None, "joint_error_rad": None}  # fmt: skip


def _run_task(task: tuple) -> dict[str, Any]:
    from uniact_core.errors import TamperError

    name, options, (fed, fed_fps), (clean, clean_fps), category, seed, root, judge = task
    tracker = judged_tracker(name, options, judge)
    hz = tracker.control_hz
    fed_clip = MotionClip(fed, fed_fps, *(root or (None, None))).resample(hz)
    clean_clip = MotionClip(clean, clean_fps).resample(hz)
    try:
        result = tracker.run(fed_clip, seed=seed)
    except TamperError as exc:
        return tampered_run(str(exc))
    return measure(result, clean_clip, category)


def _is_terminal() -> bool:
    from rich.console import Console

    return Console().is_terminal


def execute(tasks: list[tuple], workers: int, progress, run: ResumableRun) -> list[dict]:
    total = len(tasks)
    bar = None
    if progress is True and not _is_terminal():
        step = max(1, total // 20)  # a log file: one line per 5 %

        def tick(done: int) -> None:
            if done % step == 0 or done == total:
                print(f"tracking {done}/{total}", file=sys.stderr, flush=True)

    elif progress is True:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        bar = Progress(
            TextColumn("tracking"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn()
        )
        bar.start()
        job = bar.add_task("tracking", total=total)
        tick = lambda done: bar.update(job, completed=done)
    elif callable(progress):
        tick = lambda done: progress(done, total)
    else:
        tick = lambda done: None
    stored = {i: run.stored_json(str(i)) for i in range(total)}  # finished by an interrupted identical run
    results: dict[int, dict] = {i: r for i, r in stored.items() if r is not None}
    pending = [i for i in range(total) if i not in results]

    def done(i: int, result: dict) -> None:
        results[i] = result
        run.put_json(str(i), result)
        tick(len(results))

    try:
        tick(len(results))
        if workers <= 1 or len(pending) <= 1:
            for i in pending:
                done(i, _run_task(tasks[i]))
        else:
            import multiprocessing as mp

            # spawn: the parent may hold torch / OpenMP threads (tokenizer), which fork does not survive
            with mp.get_context("spawn").Pool(min(workers, len(pending)), initializer=_worker_init) as pool:
                for i, r in zip(pending, pool.imap(_run_task, [tasks[i] for i in pending], chunksize=1)):
                    done(i, r)
    finally:
        if bar is not None:
            bar.stop()
    return [results[i] for i in range(total)]
