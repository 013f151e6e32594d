"""Benchmark uniact_fsq.fsq.FSQ against vector_quantize_pytorch.FSQ, and streaming decode latency.

Usage::

    python bench/bench_fsq.py [--tokens 16,65536] [--repeats 50] [--fps 50] [--seconds 10]

Prints markdown tables. ``vector-quantize-pytorch`` is a benchmark-only peer
(``pip install vector-quantize-pytorch``); without it, only our numbers are printed.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from uniact_fsq.autoencoder import ChunkedDecoder, FSQAutoencoder, FSQConfig
from uniact_fsq.fsq import FSQ

LEVELS = [8, 8, 8, 6, 5]


def time_call(fn: Callable[[], object], repeats: int, warmup: int = 3) -> list[float]:
    """Wall-clock seconds of each of ``repeats`` calls after ``warmup`` untimed calls."""
    for _ in range(warmup):
        fn()
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def fmt_ms(samples: list[float]) -> str:
    return f"{statistics.median(samples) * 1e3:.3f}"


def bench_quantizer(n_tokens: int, repeats: int) -> None:
    torch.manual_seed(0)
    z = torch.randn(1, n_tokens, len(LEVELS)) * 2.0
    ours = FSQ(LEVELS)
    impls: dict[str, Callable[[], object]] = {"uniact_fsq.fsq.FSQ": lambda: ours(z)}
    try:
        from vector_quantize_pytorch import FSQ as PeerFSQ
    except ImportError:
        PeerFSQ = None
    if PeerFSQ is not None:
        peer = PeerFSQ(LEVELS)
        impls["vector_quantize_pytorch.FSQ"] = lambda: peer(z)
    rows: list[tuple[str, list[float]]] = [(name, []) for name in impls]
    with torch.no_grad():
        q_ours, i_ours = ours(z)
        if PeerFSQ is not None:
            q_peer, i_peer = peer(z)
        # Alternate the implementations call by call, so load from other processes on a shared
        # machine hits both alike; min is the least disturbed estimate, median the typical one.
        for _ in range(repeats):
            for (_, samples), fn in zip(rows, impls.values()):
                samples.extend(time_call(fn, 1, warmup=1))

    print(f"### FSQ quantization, levels {LEVELS}, input [1, {n_tokens}, {len(LEVELS)}] float32, no grad\n")
    print("| implementation | median ms / call | min ms / call | M tokens / s (median) | time ratio vs ours (median, min) |")
    print("|---|---:|---:|---:|---:|")
    base_med, base_min = statistics.median(rows[0][1]), min(rows[0][1])
    for name, samples in rows:
        med, low = statistics.median(samples), min(samples)
        print(
            f"| {name} | {med * 1e3:.3f} | {low * 1e3:.3f} | {n_tokens / med / 1e6:.1f} "
            f"| {med / base_med:.2f}x, {low / base_min:.2f}x |"
        )
    print()
    if PeerFSQ is not None:
        idx_agree = (i_ours == i_peer).double().mean().item()
        code_agree = torch.isclose(q_ours, q_peer.to(q_ours.dtype)).all(dim=-1).double().mean().item()
        peer_book = peer.implicit_codebook
        ours_book = ours.indices_to_codes(torch.arange(ours.codebook_size))
        book_agree = torch.isclose(ours_book, peer_book).all(dim=-1).double().mean().item()
        print("| agreement with vector_quantize_pytorch | fraction |")
        print("|---|---:|")
        print(f"| indices on the same input | {idx_agree:.6f} |")
        print(f"| quantized values on the same input | {code_agree:.6f} |")
        print(f"| codebook (index → code) over all {ours.codebook_size} indices | {book_agree:.6f} |")
        print()
    else:
        print("(vector_quantize_pytorch not installed: peer comparison skipped)\n")


def bench_decoder(fps: float, seconds: float, repeats: int, hidden: int, input_dim: int) -> None:
    torch.manual_seed(0)
    cfg = FSQConfig(input_dim, LEVELS, hidden=hidden, downsample=2)
    model = FSQAutoencoder(cfg).eval()
    n_frames = round(fps * seconds)
    n_tokens = n_frames // cfg.downsample
    indices = torch.randint(0, model.codebook_size, (n_tokens,))
    decoder = ChunkedDecoder(model)

    with torch.inference_mode():
        offline_samples = time_call(lambda: model.decode(indices.unsqueeze(0)), repeats)
        offline = model.decode(indices.unsqueeze(0))[0]

    # Per-token streaming: time every push of one token over the whole clip, several passes.
    per_token: list[float] = []
    streamed = None
    for pass_no in range(max(1, repeats // 5)):
        decoder.reset()
        frames = []
        for k in range(n_tokens):
            t0 = time.perf_counter()
            frames.append(decoder.push(indices[k : k + 1]))
            dt = time.perf_counter() - t0
            if pass_no > 0 or k >= 5:  # first pushes of the first pass warm the allocator up
                per_token.append(dt)
        streamed = torch.cat(frames)
    assert streamed is not None
    max_err = (streamed - offline).abs().max().item()

    chunk8: list[float] = []
    decoder.reset()
    for k in range(0, n_tokens - 8 + 1, 8):
        t0 = time.perf_counter()
        decoder.push(indices[k : k + 8])
        chunk8.append(time.perf_counter() - t0)

    off_med = statistics.median(offline_samples)
    tok_med = statistics.median(per_token)
    n_params = sum(p.numel() for p in model.parameters())
    print(
        f"### Decoder, hidden {hidden}, input_dim {input_dim}, downsample {cfg.downsample}, "
        f"{n_params / 1e6:.2f} M params; clip {seconds:g} s at {fps:g} fps = {n_frames} frames = {n_tokens} tokens\n"
    )
    print("| mode | median ms | ms per token | p90 ms |")
    print("|---|---:|---:|---:|")
    print(
        f"| offline `decode` of the whole clip | {off_med * 1e3:.3f} | {off_med / n_tokens * 1e3:.4f} "
        f"| {statistics.quantiles(offline_samples, n=10)[-1] * 1e3:.3f} |"
    )
    print(
        f"| `ChunkedDecoder.push`, 1 token | {tok_med * 1e3:.3f} | {tok_med * 1e3:.4f} "
        f"| {statistics.quantiles(per_token, n=10)[-1] * 1e3:.3f} |"
    )
    c8 = statistics.median(chunk8)
    print(f"| `ChunkedDecoder.push`, 8 tokens | {c8 * 1e3:.3f} | {c8 / 8 * 1e3:.4f} | {statistics.quantiles(chunk8, n=10)[-1] * 1e3:.3f} |")
    print()
    print(
        f"Streaming 1 token at a time over the clip: {tok_med * n_tokens * 1e3:.1f} ms total "
        f"({tok_med * n_tokens / off_med:.1f}x the offline decode); max |streamed - offline| = {max_err:.2e}.\n"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tokens", default="16,65536", help="comma-separated tokens per quantizer call")
    parser.add_argument("--repeats", type=int, default=50, help="timed repetitions")
    parser.add_argument("--fps", type=float, default=50.0, help="frame rate of the decoded clip")
    parser.add_argument("--seconds", type=float, default=10.0, help="clip length for the decoder benchmark")
    parser.add_argument("--hidden", type=int, default=256)
    parser.add_argument("--input-dim", type=int, default=29)
    parser.add_argument("--threads", type=int, default=0, help="torch intra-op threads (0: torch default)")
    args = parser.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)

    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {torch.get_num_threads()} threads, CPU\n")
    for n_tokens in (int(n) for n in args.tokens.split(",")):
        bench_quantizer(n_tokens, args.repeats)
    bench_decoder(args.fps, args.seconds, args.repeats, args.hidden, args.input_dim)


if __name__ == "__main__":
    main()
