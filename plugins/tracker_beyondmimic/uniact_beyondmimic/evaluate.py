"""Is a tracker candidate better? Issue 13's targets, judged by the core (fall rule, MPJPE,
:func:`uniact_core.sim.metrics.performed`, :func:`uniact_core.sim.metrics.root_path_error`):
the held-out real source (10 s pieces), UA-Net-mini's trajectory test walks (root path; success =
no fall and root path RMSE < 1 m), the whole holosoma dance fed as joints only (``--dance``) and
the no-regression check on UA-Net-mini's text/music test clips.

    .venv/bin/python -m uniact_beyondmimic.evaluate --policy runs/X/policy.onnx \\
        --real data/real-g1 --data data/ua-net-mini-demo --clips 10 --json-out runs/X/targets.json

References are cut as ``uniact bench trackers`` cuts them (10 s pieces, the first 10 s of a
dataset clip) but keep their root: the judge's fall rule then compares with the reference's own
lean (a box lift pitches the pelvis ~40°) and the pelvis path is measured. The student sees no
root either way; ``holosoma-wbt`` (the privileged teacher) uses the root's orientation.
``--policy`` is any ONNX the ``beyondmimic`` tracker loads; ``--tracker`` names another
registered tracker instead (e.g. the shipped student or ``holosoma-wbt``).
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

#: Issue 13's trajectory success: no fall and the pelvis path within this RMSE of the reference's.
WALK_SUCCESS_M = 1.0


def _judge(tracker: str, policy: str | None):
    from uniact_core.plugins import get_registry

    return get_registry().tracker(tracker, **({"policy": policy} if policy else {}))


def _run(job: tuple) -> dict:
    import torch

    from uniact_core.sim.metrics import metrics, performed, root_path_error, track_clip

    torch.set_num_threads(1)
    tracker, policy, group, name, clip, seed = job
    judge = _judge(tracker, policy)
    result, ref = track_clip(judge, clip, seed=seed)
    m = metrics(result, ref)
    n = len(result.dof_pos)
    rmse = float(np.sqrt(((result.dof_pos - ref.dof_pos[:n]) ** 2).mean()))
    path = None
    if ref.root_pos is not None and ref.root_quat is not None:
        path = root_path_error(result.root_pos, result.root_quat, ref.root_pos, ref.root_quat)[0]
    return {"group": group, "clip": name, "frames": n, "tracked_s": n / ref.fps, "seconds": ref.duration, "fell": bool(result.fell),
            "fall_time_s": (result.fall_step + 1) / ref.fps if result.fell else None,
            "mpjpe_cm": float(m["mpjpe_cm"]), "joint_rmse_rad": rmse, "root_path_rmse_m": path,
            "performed": performed(result.fell, float(m["mpjpe_cm"])),
            "walked": path is not None and not result.fell and path < WALK_SUCCESS_M}  # fmt: skip


def references(real: str | None, data: str | None, clips: int, seconds: float, seed: int = 0,
               dance: bool = False) -> list[tuple[str, str, object]]:  # fmt: skip
    """``(group, name, clip)``: the real corpus's test pieces (``real-test``), its eval pieces
    (``real-eval``, the box lift), UA-Net-mini test trajectory walks (``walk``, with their root)
    and text/music clips, and with ``dance`` the whole holosoma dance without its orientation."""
    from uniact_core.dataset import Dataset
    from uniact_core.evaluation.tracking.references import crop, pieces, select_clips

    out = []
    if real:
        ds = Dataset(real)
        for split in ("test", "eval"):
            for record in ds.select(modality="motion", split=split):
                for i, piece in enumerate(pieces(ds.motion(record), seconds, keep_root=True)):
                    out.append((f"real-{split}", f"{record.labels.get('source', record.id)}-{i:02d}", piece))
    if data:
        ds = Dataset(data)
        for modality, group in (("trajectory", "walk"), ("text", "text"), ("music", "music")):
            for record in select_clips(ds, modality, "test", clips, seed):
                out.append((group, record.id, crop(ds.motion(record), seconds, 0.0, keep_root=True)))
    if dance:
        from uniact_core.sim.references import holosoma_dance_clip

        out.append(("dance", "holosoma-dance-131s", holosoma_dance_clip()))
    return out


def evaluate(tracker: str, policy: str | None, refs, workers: int = 2, seed: int = 0) -> dict:
    jobs = [(tracker, policy, g, n, c, seed) for g, n, c in refs]
    if workers > 0:
        with ProcessPoolExecutor(workers) as pool:
            runs = list(pool.map(_run, jobs))
    else:
        runs = [_run(j) for j in jobs]
    groups = {}
    for g in dict.fromkeys(r["group"] for r in runs):
        rs = [r for r in runs if r["group"] == g]
        groups[g] = {"runs": len(rs), "no_fall_pct": 100 * float(np.mean([not r["fell"] for r in rs])),
                     "performed_pct": 100 * float(np.mean([r["performed"] for r in rs])),
                     "mpjpe_cm": float(np.mean([r["mpjpe_cm"] for r in rs])),
                     "joint_rmse_rad": float(np.mean([r["joint_rmse_rad"] for r in rs])),
                     "mean_time_tracked_s": float(np.mean([r["tracked_s"] for r in rs]))}  # fmt: skip
        paths = [r["root_path_rmse_m"] for r in rs if r["root_path_rmse_m"] is not None]
        if paths:
            groups[g]["root_path_rmse_m"] = float(np.mean(paths))
            groups[g]["walked_pct"] = 100 * float(np.mean([r["walked"] for r in rs]))
    return {"tracker": tracker, "policy": policy, "groups": groups, "runs": runs}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m uniact_beyondmimic.evaluate", description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", help="ONNX policy for the beyondmimic tracker")
    parser.add_argument("--tracker", default="beyondmimic")
    parser.add_argument("--real", help="real corpus directory (its test and eval splits)")
    parser.add_argument("--data", help="UA-Net-mini directory (test text/music clips)")
    parser.add_argument("--clips", type=int, default=10)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--dance", action="store_true", help="also the whole 131.5 s holosoma dance, joints only")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json-out")
    args = parser.parse_args(argv)
    try:
        if not (args.real or args.data):
            raise ValueError("give --real and/or --data")
        for path in (args.real, args.data):
            if path and not (Path(path) / "index.json").is_file():
                raise ValueError(f"{path}: not a UniAct dataset directory")
        if args.policy and not Path(args.policy).is_file():
            raise ValueError(f"--policy {args.policy}: no such file")
        refs = references(args.real, args.data, args.clips, args.seconds, args.seed, args.dance)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    result = evaluate(args.tracker, args.policy, refs, args.workers, args.seed)
    for g, row in result["groups"].items():
        print(f"{g:>10}: {row['runs']:3d} runs, no fall {row['no_fall_pct']:5.1f} %, performed {row['performed_pct']:5.1f} %, "
              f"MPJPE {row['mpjpe_cm']:5.2f} cm, joint RMSE {row['joint_rmse_rad']:.3f} rad, "
              f"tracked {row['mean_time_tracked_s']:.1f} s"
              + (f", root path RMSE {row['root_path_rmse_m']:.2f} m, walked {row['walked_pct']:5.1f} %"
                 if "root_path_rmse_m" in row else ""))  # fmt: skip
    if args.json_out:
        Path(args.json_out).write_text(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
