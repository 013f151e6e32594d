"""``uniact bench latency``: the timing breakdown of paper Table 3, measured end to end.

The server runs in this process (its own event-loop thread) on a loopback port; a real
:class:`StreamClient` plays the stream through a 50 Hz :class:`Player` that feeds a tracker.
The motion streams continuously; every ~0.4 s a new instruction preempts the current one.
Per instruction:

* motion generation — server: instruction received → first motion token (prompt + 1 step)
* token decode — server: one ``ChunkedDecoder.push`` of ``chunk`` tokens
* motion track — client: one ``tracker.step`` (``beyondmimic`` if installed, else ``pd``)
* transmission — server hands the ``started`` event to the socket → client receives it
  (same process, same monotonic clock; loopback)
* model latency — generation + decode + track (the paper's definition)
* total delay — client sends the instruction → first 50 Hz tick that executes a frame of it
  (includes the ≤ ``lead`` s of old motion still ahead in the cache)

``stages`` breaks the motion generation down (:data:`uniact_core.streaming.timing.STAGES`:
noticing the instruction, the worker's token boundary, model-lock waits, prompt encoding, the
``started`` hand-off, prefill), median / p95 per stage in ms.
"""

from __future__ import annotations

import json
import os
import random
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from uniact_core.atomic import write_text_atomic
from uniact_core.streaming.protocol import DEFAULT_LEAD

TEXTS = ["wave the left hand", "raise the right arm and wave", "wave the right hand", "raise the left arm and wave"]
COLUMNS = [
    ("generation_ms", "Motion generation"),
    ("decode_ms", "Token decode"),
    ("track_ms", "Motion track"),
    ("transmission_ms", "Data transmission"),
    ("model_latency_ms", "Model latency"),
    ("total_delay_ms", "Total delay"),
]
PAPER_H100 = {"generation_ms": 14.1, "decode_ms": 0.98, "track_ms": 3.49, "transmission_ms": 33.5,
              "model_latency_ms": 52.1, "total_delay_ms": 264.0}  # fmt: skip


def make_tracker(registry, name: str | None = None):
    """``(name, tracker)``: the one asked for, else the first that loads of those registered as the
    ``stream`` tracker (``beyondmimic``: needs its policy), then as the ``baseline`` (``pd``)."""
    from uniact_core.errors import UniactError

    if name:
        return name, registry.tracker(name)
    candidates = list(dict.fromkeys(registry.trackers_with("stream") + registry.trackers_with("baseline")))
    for candidate in candidates:
        try:
            tracker = registry.tracker(candidate)
            tracker.reset()
            return candidate, tracker
        except (UniactError, OSError):
            continue
    need = " or ".join(candidates) or "a tracker registered with the role 'stream' or 'baseline'"
    raise UniactError(f"no tracker available for the latency benchmark (need {need})")


def measure_chunk(generator, chunk: int, instructions: int, registry=None, tracker: str | None = None,
                  lead: float = DEFAULT_LEAD, interval: float = 0.4, seed: int = 0, cut: bool = True,
                  adaptive: bool = True, guidance: float | None = None, search: int = 1,
                  search_horizon: float = 0.0) -> dict[str, Any]:  # fmt: skip
    """One server with ``chunk``; ``instructions`` preempting instructions (in place when ``cut``,
    else queued behind the motion sent); raw samples in ms. ``adaptive``: the lead is sized from
    the measured production times with ``lead`` its ceiling, else fixed at ``lead``. ``guidance`` and
    ``search``, ``search_horizon``: the server's defaults for every instruction (classifier-free
    guidance, candidates per chunk, seconds per search decision)."""
    from uniact_core.plugins import get_registry
    from uniact_core.streaming.client import Player, StreamClient
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.server import StreamServer

    registry = registry or get_registry()
    tracker, robot = make_tracker(registry, tracker)
    rng = random.Random(seed)
    server = StreamServer(generator, ServerConfig(port=0, chunk=chunk, lead=lead, adaptive_lead=adaptive, guidance=guidance,
                                                  search=search, search_horizon=search_horizon))  # fmt: skip
    server.start_in_thread()
    lock = threading.Lock()
    track_s: list[float] = []
    executed: dict[int, float] = {}  # first seq of an instruction -> monotonic time of the tick executing it
    starts: set[int] = set()
    state = {"reset": False}

    def on_tick(q, info) -> None:
        if q is None:
            return
        if not state["reset"]:
            robot.reset(q)
            state["reset"] = True
        t = time.perf_counter()
        result = robot.step(q)
        track_s.append(time.perf_counter() - t)
        if result.fell:
            robot.reset(q)
        with lock:
            # a cut reuses sequence numbers: old frames numbered >= s may play until the cut frame
            # has arrived, so s counts only once the cache holds the instruction's first frame
            held = set(client.cache.instruction_starts) if starts else ()
            for s in [s for s in starts if info.seq is not None and info.seq >= s and s in held]:
                executed[s] = info.time
                starts.discard(s)

    client = StreamClient(server.url).start()
    player = Player(client.cache, on_tick)
    samples: dict[str, list[float]] = {k: [] for k, _ in COLUMNS}
    stages: dict[str, list[float]] = {}
    try:
        player.start(seconds=instructions * (interval + 2.0) + 30)
        client.instruct(text=TEXTS[0], seconds=60, min_seconds=60, seed=seed)  # warm-up stream
        client.wait_event(lambda e: e.get("type") == "started", 30)
        time.sleep(1.0)
        sent_at: dict[int, float] = {}
        for i in range(instructions):
            sent = client.instruct(text=TEXTS[(i + 1) % len(TEXTS)], seconds=60, min_seconds=60, seed=seed + i + 1, cut=cut)
            started = client.wait_event(lambda e, sent=sent: e.get("type") == "started" and e.get("id") not in sent_at.values() and e["_recv"] >= sent, 30)
            sent_at[i] = started["id"]
            samples["transmission_ms"].append(1000 * (started["_recv"] - started["server_time"]))
            with lock:
                starts.add(started["first_seq"])
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:
                with lock:
                    if started["first_seq"] in executed:
                        samples["total_delay_ms"].append(1000 * (executed[started["first_seq"]] - sent))
                        break
                time.sleep(0.002)
            time.sleep(interval * rng.uniform(0.75, 1.25))
        client.stop_motion()
        ids = set(sent_at.values())
        done = {e["id"]: e for e in list(client.events) if e.get("type") == "done" and e.get("id") in ids}
        deadline = time.monotonic() + 10
        while len(done) < len(ids) and time.monotonic() < deadline:
            time.sleep(0.05)
            done = {e["id"]: e for e in list(client.events) if e.get("type") == "done" and e.get("id") in ids}
    finally:
        player.stop()
        client.close()
        server.shutdown()
        pacing = server.lead.as_dict()
    track_ms = float(np.median(track_s)) * 1000 if track_s else float("nan")
    for event in done.values():
        timing = event["timing"]
        if timing["first_token_ms"] is None or timing["decode_ms_per_chunk"] is None:
            continue
        samples["generation_ms"].append(timing["first_token_ms"])
        samples["decode_ms"].append(timing["decode_ms_per_chunk"])
        samples["model_latency_ms"].append(timing["first_token_ms"] + timing["decode_ms_per_chunk"] + track_ms)
        for stage, ms in (timing.get("stages") or {}).items():
            stages.setdefault(stage, []).append(ms)
        if timing.get("prefill_cpu_ms") is not None:  # beside prefill_ms: wall minus this = waiting for a core/GIL
            stages.setdefault("prefill_cpu_ms", []).append(timing["prefill_cpu_ms"])
    samples["track_ms"] = [1000 * s for s in track_s]
    return {"chunk": chunk, "tracker": tracker, "lead_s": lead, "adaptive_lead": adaptive, "cut": cut, "instructions": instructions,
            "replaced_frames": client.cache.replaced, "late_cuts": client.cache.late_cuts, "gaps": client.cache.gaps,
            "underruns": client.cache.underruns, "ticks": client.cache.ticks, "max_cached_s": round(client.cache.max_frames / client.cache.fps, 3),
            "pacing": pacing, "samples": samples,
            "stage_samples": stages}  # fmt: skip


def _stats(values: list[float]) -> dict[str, Any]:
    values = np.asarray(values, dtype=np.float64)
    return {"median": float(np.median(values)) if len(values) else None,
            "p95": float(np.percentile(values, 95)) if len(values) else None, "n": len(values)}  # fmt: skip


def summarize(result: dict[str, Any]) -> dict[str, Any]:
    out = {k: v for k, v in result.items() if k not in ("samples", "stage_samples")}
    for key, _ in COLUMNS:
        out[key] = _stats(result["samples"][key])
    out["stages"] = {stage: _stats(v) for stage, v in result.get("stage_samples", {}).items()}
    return out


def markdown_table(summaries: list[dict[str, Any]], title: str) -> str:
    head = "| chunk | " + " | ".join(name for _, name in COLUMNS) + " |"
    lines = [f"**{title}** — ms, median / p95", "", head, "|" + "---|" * (len(COLUMNS) + 1)]
    fmt = lambda s: "-" if s["median"] is None else f"{s['median']:.2f} / {s['p95']:.2f}"
    for s in summaries:
        lines.append(f"| {s['chunk']} | " + " | ".join(fmt(s[k]) for k, _ in COLUMNS) + " |")
    lines.append("| paper (H100) | " + " | ".join(f"{PAPER_H100[k]:g}" for k, _ in COLUMNS) + " |")
    for s in summaries:
        if s.get("stages"):
            lines += ["", f"Motion generation by stage, chunk {s['chunk']} — ms, median / p95: "
                      + ", ".join(f"{k.removesuffix('_ms')} {fmt(v)}" for k, v in s["stages"].items())]  # fmt: skip
    return "\n".join(lines)


def run_latency(model: Path | None = None, instructions: int = 50, chunks: tuple[int, ...] = (1, 2, 4),
                json_out: Path | None = None, lead: float = DEFAULT_LEAD, generator=None, registry=None,
                cut: bool = True, adaptive: bool = True, guidance: float | None = None, search: int = 1,
                search_horizon: float = 0.0) -> dict[str, Any]:  # fmt: skip
    import platform

    import torch

    from uniact_core.generator.commands import default_generator_dir
    from uniact_core.generator.model import MotionGenerator
    from uniact_core.provenance import provenance

    torch.set_num_threads(1)
    model = Path(model) if model else default_generator_dir()
    if generator is None:
        generator = MotionGenerator.load(model, registry=registry)
    # On a shared machine the figures depend on what else runs: the 1-minute load average before
    # and after goes with them (issue 16: first-token medians of 53-66 ms at load 4.5-7 where a
    # quieter hour had given 11 ms).
    load_start = os.getloadavg()[0]
    summaries = [summarize(measure_chunk(generator, c, instructions, registry, lead=lead, cut=cut, adaptive=adaptive,
                                         guidance=guidance, search=search, search_horizon=search_horizon)) for c in chunks]  # fmt: skip
    load = (round(load_start, 2), round(os.getloadavg()[0], 2))
    report = {"model": str(model), "guidance": guidance, "search": search, "search_horizon": search_horizon, "machine": f"{platform.processor() or platform.machine()}, torch {torch.__version__}, "
              f"{torch.get_num_threads()} thread(s)", "loadavg": load, "results": summaries}  # fmt: skip
    report["made"] = provenance()
    levers = "".join([f", guidance {guidance:g}" if guidance is not None else "", f", search {search}" if search > 1 else "",
                      f", {search_horizon:g} s horizon" if search > 1 and search_horizon else ""])  # fmt: skip
    report["markdown"] = markdown_table(summaries, f"Latency, {model.name}{levers} on {report['machine']}, load average {load[0]:g} → {load[1]:g}")
    if json_out:
        write_text_atomic(json_out, json.dumps(report, indent=2))
    return report


def bench_latency_command(model: Path | None = None, instructions: int = 50, chunk: str = "1,2,4",
                          json_out: Path | None = None, lead: float = DEFAULT_LEAD, cut: bool = True,
                          adaptive: bool = True, guidance: float | None = None, search: int = 1,
                          search_horizon: float = 0.0) -> None:  # fmt: skip
    import typer

    from uniact_core.errors import UniactInputError
    from uniact_core.generator.sampling import check_guidance
    from uniact_core.generator.search import check_horizon, check_search

    try:
        chunks = tuple(int(c) for c in chunk.split(",") if c.strip())
    except ValueError:
        raise UniactInputError(f"--chunk must be a comma-separated list of integers, got {chunk!r}") from None
    if not chunks or min(chunks) < 1 or not 1 <= instructions <= 10_000:
        raise UniactInputError("--chunk values must be >= 1 and --instructions in 1..10000")
    guidance, search = check_guidance(guidance, "--guidance"), check_search(search, "--search")
    search_horizon = check_horizon(search_horizon, "--search-horizon")
    report = run_latency(model, instructions, chunks, json_out, lead, cut=cut, adaptive=adaptive, guidance=guidance, search=search,
                         search_horizon=search_horizon)  # fmt: skip
    typer.echo(report["markdown"])
    if json_out:
        typer.echo(f"wrote {json_out}")
