"""Track the same held-out real windows retargeted two ways (docs/DATASET.md, "A pinned waist").

    uniact data real --out /tmp/bvh-r2 --sources lafan-test2 --no-retarget
    .venv/bin/python bench/bench_retarget_revisions.py --old data/real-g1 --new /tmp/bvh-r2

``--old`` is a corpus assembled before the retargeting changed (here: revision 1). Both are cut
into the tracking evaluation's 10 s windows; only the test pieces (by start frame) that both hold
are tracked, each with the same tracker, and the held-out group's figures are printed side by side.
"""

from __future__ import annotations

import argparse
import json

from uniact_beyondmimic.evaluate import evaluate

from uniact_core.dataset import Dataset
from uniact_core.evaluation.tracking.references import pieces


def held_out_pieces(dataset: Dataset) -> dict[int, object]:
    return {record.labels["start_frame"]: record for record in dataset.select(modality="motion", split="test")}


def windows(dataset: Dataset, starts: set[int], seconds: float) -> list[tuple[str, str, object]]:
    return [("real-test", f"{record.labels['source']}@{record.labels['start_frame']}-{i}", piece)
            for start, record in held_out_pieces(dataset).items() if start in starts
            for i, piece in enumerate(pieces(dataset.motion(record), seconds, keep_root=True))]  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True)
    parser.add_argument("--new", required=True)
    parser.add_argument("--tracker", default="beyondmimic")
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    datasets = {"old": Dataset(args.old), "new": Dataset(args.new)}
    common = set(held_out_pieces(datasets["old"])) & set(held_out_pieces(datasets["new"]))
    print(f"{len(common)} test pieces in both")
    for label, path in (("old", args.old), ("new", args.new)):
        out = evaluate(args.tracker, None, windows(datasets[label], common, args.seconds), workers=args.workers)
        group = out["groups"]["real-test"]
        print(label, path, json.dumps({k: round(v, 3) for k, v in group.items()}))
        print("   seconds tracked:", [round(r["tracked_s"], 1) for r in out["runs"]])


if __name__ == "__main__":
    main()
