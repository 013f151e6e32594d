"""Does the trajectory condition's layout decide whether a generator turns? Two tiny generators,
trained the same way on the same walks, one per layout of the trajectory condition:

* ``prefix``: the paper's and the shipped generator's (``<trajectory> heading changes </trajectory>
  <SOM> motion``);
* ``aligned``: :func:`uniact_core.generator.sequences.aligned_example` (heading relative to the
  window's start, each code placed before the motion tokens of its time, 1 s ahead).

Scored on the test walks' first window by the root their stance feet imply (foot odometry, as
``uniact eval generation``): the correlation of the net turn with the target's and the root RMSE.

    OMP_NUM_THREADS=1 nice -n 10 .venv/bin/python bench/bench_trajectory_layout.py --data data/traj-walks \
        --steps 250 --batch 8 --hidden 64 --lr 3e-3 --seed 0      # docs/MODELS.md, ~20 min on 2 loaded cores

``--data`` is a UniAct dataset with trajectory clips (built here from UA-Net-mini's walk synthesis
when the directory does not exist; never data/ua-net-mini-demo's). Prints one JSON line per layout.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np
import torch

from uniact_core.dataset import Dataset
from uniact_core.generator.model import GeneratorSpec, MotionGenerator
from uniact_core.generator.sampling import Sampling, generate_conditioned
from uniact_core.generator.sequences import (
    HISTORY_TOKENS,
    IGNORE,
    aligned_window_examples,
    cumulative_sizes,
    window_examples,
)
from uniact_core.generator.training import collate, tokenize_dataset
from uniact_core.odometry import kinematic_root
from uniact_core.rotations import yaw_of
from uniact_core.vocabulary import build_vocabulary

WINDOW = 10.0
LOOKAHEAD = 1.0  # aligned_window_examples' default


def rates(vocab) -> tuple[float, float]:
    """(motion tokens/s, trajectory codes/s) of the installed tokenizers."""
    return float(vocab.tokenizer("motion").token_rate), float(vocab.tokenizer("trajectory").token_rate)


def walks_dataset(out: Path, seconds: float, base: float, seed: int) -> Path:
    from uniact_ua_net_mini.synth import modality_rng
    from uniact_ua_net_mini.trajectory_walks import generate_trajectory_samples

    from uniact_core.dataset.format import write_dataset

    samples = generate_trajectory_samples(modality_rng(seed, "trajectory"), seconds, base)
    return write_dataset(out, samples, {"name": "ua-net-mini-walks", "scale": f"{seconds:g}s"}, seed)


def examples_for(layout, vocab, clips, rng, epochs, cumulative):
    out = []
    for clip in clips:
        clip.texts = []  # the trajectory alone: "walk along the path" carries no turn
        for _ in range(epochs):
            if layout == "prefix":
                out += window_examples(vocab, "motion", clip, WINDOW, rng)
            else:
                out += aligned_window_examples(vocab, "motion", clip, WINDOW, rng, lookahead=LOOKAHEAD, cumulative=cumulative)
    return out


def train(generator, examples, steps, batch, lr, seed, log):
    model = generator.model
    model.train()
    # motion rows and <EOM> (a target where a window reaches its clip's end), as training.py
    allowed = torch.cat([torch.from_numpy(generator.target_rows()), torch.tensor([generator.eom_row()])])
    row_to_class = torch.full((len(generator.id_map),), -1, dtype=torch.long)
    row_to_class[allowed] = torch.arange(len(allowed))
    rows = [(generator.id_map.to_rows(e.input_ids), e.labels) for e in examples]
    lookup = generator.id_map.lookup
    optimizer = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=0.01)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimizer, max_lr=lr, total_steps=steps, pct_start=0.1)
    rng = np.random.default_rng(seed)
    started = time.perf_counter()
    for step in range(steps):
        pick = rng.integers(0, len(rows), size=batch)
        items = [{"input_ids": rows[i][0], "labels": np.where(rows[i][1] == IGNORE, IGNORE, lookup[np.maximum(rows[i][1], 0)])} for i in pick]
        b = collate(items)
        hidden = model.model(input_ids=b["input_ids"], attention_mask=b["attention_mask"]).last_hidden_state[:, :-1]
        targets = b["labels"][:, 1:]
        keep = targets != IGNORE
        logits = hidden[keep] @ model.get_output_embeddings().weight[allowed].T
        loss = torch.nn.functional.cross_entropy(logits, row_to_class[targets[keep]])
        optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        optimizer.step()
        schedule.step()
        if (step + 1) % 100 == 0:
            log(f"  step {step + 1}: loss {loss.item():.3f} ({time.perf_counter() - started:.0f} s)")
    model.eval()
    return time.perf_counter() - started


def generate(generator, codes, n, seed):
    """``n`` motion codes for the trajectory ``codes`` of one window (first window, no history),
    through the production path (``generate_conditioned``, which lays the codes out as the
    generator's ``spec.condition_layout`` says), as ``uniact eval generation`` does."""
    target_rate, rate = rates(generator.vocab)
    conditions = {"trajectory": np.asarray(codes)}
    all_rates = {"trajectory": rate, "motion": target_rate}
    tokens = generate_conditioned(generator, conditions, all_rates, target_rate, None, n / target_rate, Sampling(seed=seed))
    return np.array(list(tokens))


def score(generator, dataset, records, clips, seed):
    target = generator.vocab.tokenizer("motion")
    target_rate, _ = rates(generator.vocab)
    turns, wants, errors = [], [], []
    for k, (record, clip) in enumerate(zip(records, clips)):
        n = min(len(clip.target), round(WINDOW * target_rate))
        codes = clip.conditions["trajectory"]  # generate_conditioned cuts the window's codes (and lookahead)
        motion = dataset.motion(record)
        frames = round(n / target_rate * motion.fps)
        start, yaw0 = motion.root_pos[0, :2], float(yaw_of(motion.root_quat[0]))
        dof = target.decode(generate(generator, codes, n, seed + k)).dof_pos[:frames]
        root, yaw = kinematic_root(dof, start_xy=start, start_yaw=yaw0)
        truth = np.unwrap(yaw_of(motion.root_quat[:frames]))
        turns.append(float(yaw[-1] - yaw[0]))
        wants.append(float(truth[len(dof) - 1] - truth[0]))
        m = min(len(root), len(motion.root_pos))
        errors.append(float(np.sqrt(np.mean(np.sum((root[:m, :2] - motion.root_pos[:m, :2]) ** 2, axis=1)))))
    r = float(np.corrcoef(turns, wants)[0, 1]) if np.std(turns) > 0 else 0.0
    return {"turn_r": round(r, 3), "root_rmse_m": round(float(np.mean(errors)), 3),
            "mean_abs_turn_deg": round(math.degrees(float(np.mean(np.abs(turns)))), 1),
            "target_mean_abs_turn_deg": round(math.degrees(float(np.mean(np.abs(wants)))), 1)}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=Path("data/traj-walks"))
    parser.add_argument("--seconds", type=float, default=1200.0, help="walks to synthesize when --data does not exist")
    parser.add_argument("--steps", type=int, default=600)
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--hidden", type=int, default=128)
    parser.add_argument("--layers", type=int, default=2)
    parser.add_argument("--lr", type=float, default=2e-3)
    parser.add_argument("--epochs", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--layouts", default="prefix,aligned")
    args = parser.parse_args()
    torch.set_num_threads(1)
    log = lambda text: print(text, flush=True)
    if not (args.data / "index.json").is_file():
        if args.data.resolve() == Path("data/ua-net-mini-demo").resolve():
            raise SystemExit("refusing to write data/ua-net-mini-demo")
        started = time.perf_counter()
        walks_dataset(args.data, args.seconds, args.seconds / 4, args.seed)
        log(f"synthesized {args.data} in {time.perf_counter() - started:.0f} s")
    vocab = build_vocabulary("substitute")
    dataset = Dataset(args.data)
    trajectory = [r for r in dataset.clips if r.modality == "trajectory"]
    dataset.clips = trajectory
    train_clips = tokenize_dataset(vocab, dataset, "train", "motion", log=None)
    test_records = dataset.select(split="test")
    test_clips = tokenize_dataset(vocab, dataset, "test", "motion", log=None)
    cumulative = cumulative_sizes(vocab, ["trajectory"])
    log(f"{len(train_clips)} train / {len(test_clips)} test walks; history {HISTORY_TOKENS} tokens")
    for layout in args.layouts.split(","):
        rng = np.random.default_rng(args.seed)
        examples = examples_for(layout, vocab, train_clips, rng, args.epochs, cumulative)
        spec = GeneratorSpec(hidden_size=args.hidden, layers=args.layers, heads=max(1, args.hidden // 64),
                             kv_heads=1, intermediate_size=3 * args.hidden, window_seconds=WINDOW,
                             condition_layout=layout, lookahead_seconds=LOOKAHEAD)  # fmt: skip
        generator = MotionGenerator.new_compact(vocab, set(), spec, seed=args.seed)
        log(f"{layout}: {len(examples)} examples, {np.mean([len(e.input_ids) for e in examples]):.0f} tokens each")
        seconds = train(generator, examples, args.steps, args.batch, args.lr, args.seed, log)
        train_records = dataset.select(split="train")[: len(test_records)]
        row = {"layout": layout, "steps": args.steps, "train_s": round(seconds), "hidden": args.hidden, "layers": args.layers,
               "seed": args.seed, "test": score(generator, dataset, test_records, test_clips, args.seed),
               "train": score(generator, dataset, train_records, train_clips[: len(test_records)], args.seed)}  # fmt: skip
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
