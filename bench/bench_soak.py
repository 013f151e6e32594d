"""Soak test of ``uniact serve``: many clients at once, per-client lag, server memory before/after.

    .venv/bin/python bench/bench_soak.py [--clients 20] [--seconds 30] [--rounds 2] [--max-sessions N] [--json-out soak.json]

The server runs as its own process (``uniact serve`` on a free loopback port; its RSS is read
from /proc), the clients are threads here, each a real WebSocket client that asks for
``--seconds`` of motion at once. A client's **lag** is how far its stream fell behind real time:
``(now - first frame received) - newest frame time``, its maximum over the run (a server that
keeps up stays near ``-lead``: it runs ahead by its lead). Clients the server refuses get the
``server full`` error. Without ``--max-sessions`` the server admits what it measured it can
stream in real time; ``--max-sessions 20`` shows what admitting everyone does.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def start_server(port: int, max_sessions: int | None, model: Path | None) -> tuple[subprocess.Popen, str]:
    exe = Path(sys.executable).parent / "uniact"
    args = [str(exe), "serve", "--port", str(port)]
    if max_sessions is not None:
        args += ["--max-sessions", str(max_sessions)]
    if model is not None:
        args += ["--model", str(model)]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    capacity = ""
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:  # wait for the banner, then for the port to accept
        line = proc.stdout.readline()
        if not line:
            raise SystemExit(f"uniact serve exited with {proc.wait()}")
        if line.startswith("capacity:"):
            capacity = line.strip()
        if line.startswith("uniact serve on"):
            break
    while time.monotonic() < deadline:
        with socket.socket() as sock:
            if sock.connect_ex(("127.0.0.1", port)) == 0:
                return proc, capacity
        time.sleep(0.1)
    raise SystemExit("uniact serve did not start")


def client(url: str, seconds: float, seed: int, result: dict) -> None:
    from websockets.sync.client import connect

    from uniact_core.streaming.protocol import unpack_frame

    result.update(frames=0, lag=None, error=None, done=False)
    try:
        with connect(url, open_timeout=30, max_size=2**24) as ws:
            ws.send(json.dumps({"type": "instruct", "text": "walk forward and wave", "seconds": seconds,
                                "min_seconds": seconds, "seed": seed}))  # fmt: skip
            first, lag = None, -float("inf")
            deadline = time.monotonic() + 3 * seconds + 30
            while time.monotonic() < deadline:
                message = ws.recv(timeout=deadline - time.monotonic())
                now = time.monotonic()
                if isinstance(message, bytes):
                    frame = unpack_frame(message)
                    first = first if first is not None else now
                    lag = max(lag, (now - first) - frame.time)
                    result["frames"] += 1
                    continue
                event = json.loads(message)
                if event["type"] == "error":
                    result["error"] = event["message"]
                    return
                if event["type"] == "done":
                    result["done"] = True
                    break
            result["lag"] = lag if first is not None else None
    except Exception as exc:  # noqa: BLE001 - a refused or dropped connection is a result, not a crash
        result["error"] = result["error"] or f"{type(exc).__name__}: {exc}"


def run_round(url: str, clients: int, seconds: float) -> list[dict]:
    results = [{} for _ in range(clients)]
    threads = [threading.Thread(target=client, args=(url, seconds, i, results[i])) for i in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def summarize(results: list[dict]) -> dict:
    served = [r for r in results if r["done"]]
    lags = sorted(r["lag"] for r in served if r["lag"] is not None)
    full = [r for r in results if r["error"] and "server full" in r["error"]]
    other = [r["error"] for r in results if r["error"] and "server full" not in r["error"]]
    return {
        "served": len(served), "refused_full": len(full), "other_errors": other,
        "lag_s": {"min": round(lags[0], 3), "median": round(lags[len(lags) // 2], 3), "max": round(lags[-1], 3)} if lags else None,
        "per_client_lag_s": [None if r["lag"] is None else round(r["lag"], 3) for r in results],
    }  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=30.0)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--max-sessions", type=int, default=None)
    parser.add_argument("--model", type=Path, default=None)
    parser.add_argument("--json-out", type=Path, default=None)
    args = parser.parse_args()

    port = free_port()
    proc, capacity = start_server(port, args.max_sessions, args.model)
    url = f"ws://127.0.0.1:{port}"
    report = {"clients": args.clients, "seconds": args.seconds, "max_sessions": args.max_sessions or "measured",
              "capacity": capacity, "cpus": os.cpu_count(), "rounds": []}  # fmt: skip
    try:
        time.sleep(1.0)
        report["rss_mb_start"] = round(rss_mb(proc.pid), 1)
        print(f"{capacity}\nserver RSS at start: {report['rss_mb_start']:.0f} MB", flush=True)
        for i in range(args.rounds):
            started = time.monotonic()
            results = run_round(url, args.clients, args.seconds)
            wall = time.monotonic() - started
            time.sleep(3.0)  # sessions close, the server trims its heap
            summary = {**summarize(results), "wall_s": round(wall, 1), "rss_mb_after": round(rss_mb(proc.pid), 1)}
            report["rounds"].append(summary)
            lag = summary["lag_s"] or {}
            print(f"round {i + 1}: {summary['served']} served, {summary['refused_full']} refused (server full), "
                  f"lag min/median/max {lag.get('min')}/{lag.get('median')}/{lag.get('max')} s, wall {wall:.1f} s, "
                  f"server RSS after {summary['rss_mb_after']:.0f} MB"
                  + (f", other errors: {summary['other_errors'][:3]}" if summary["other_errors"] else ""), flush=True)  # fmt: skip
    finally:
        proc.terminate()
        proc.wait(10)
    if args.json_out:
        args.json_out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
