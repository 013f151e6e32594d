"""Issue 18, replayed: every row of its table, then property-based tests over the inputs.

Each test names the row it replays. Servers are real (ephemeral loopback ports), clients are
real WebSocket clients or the real ``uniact`` command (in-process through ``cli.main`` where the
failure happens before any model work, as a subprocess where a signal or the exit code of the
process itself is the point). Bounds are about correctness (how far ahead of real time, how big a
joint jump, how much memory), generous enough for a loaded 2-core machine.
"""

from __future__ import annotations

import io
import json
import os
import resource
import signal
import socket
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from uniact_core import limits
from uniact_core.errors import UniactError, UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.streaming.capacity import CAPACITY_HEADROOM, Capacity
from uniact_core.streaming.config import ServerConfig
from uniact_core.streaming.protocol import unpack_frame
from uniact_core.streaming.server import StreamServer
from uniact_core.streaming.session import Session

JUMP_BOUND = 0.5  # rad per 30 fps frame, as in tests/test_streaming.py (the docs' promise)
WAVE = MotionClip(np.zeros((30, 29), dtype=np.float32), 30.0)


def _npy(array: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.lib.format.write_array(buffer, np.asanyarray(array))
    return buffer.getvalue()


def rss_peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def until_answer(ws, timeout: float = 30.0) -> tuple[list, list]:
    """Frames and events up to the first done/error/pong."""
    frames, events = [], []
    deadline = time.monotonic() + timeout
    while True:
        message = ws.recv(timeout=max(0.01, deadline - time.monotonic()))
        if isinstance(message, bytes):
            frames.append(unpack_frame(message))
            continue
        event = json.loads(message)
        events.append(event)
        if event["type"] in ("done", "error", "pong"):
            return frames, events


@pytest.fixture
def cli(capsys):
    """Run ``uniact ARGS`` in-process; returns (exit code, stdout, stderr)."""
    from uniact_core.cli import main

    def run(*args: str) -> tuple[int, str, str]:
        capsys.readouterr()
        with pytest.raises(SystemExit) as exit_info:
            main([str(a) for a in args])
        out, err = capsys.readouterr()
        return exit_info.value.code, out, err

    return run


def one_line_error(result: tuple[int, str, str], *needles: str, code: int = 2) -> str:
    rc, out, err = result
    assert rc == code, (rc, out, err)
    lines = [line for line in err.strip().splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


# -- row 1: waypoints resampled before the point limit was checked ---------------------------------


def test_row1_waypoint_walks_are_sized_before_resampling(make_server, cli, tmp_path):
    server = make_server(max_sessions=4)
    before = rss_peak_mb()
    with connect(server.url, open_timeout=10) as ws:
        for spec, needle in (
            ({"waypoints": [[0, 0], [1.9e6, 0]], "speed": 1}, "5000 m"),  # was 539 -> 895 MB, then refused
            ({"waypoints": [[0, 0], [4000, 0]], "speed": 0.05}, "10,000"),  # inside the area, too many points
            ({"waypoints": [[0, 0], [1, 0]], "speed": 1e-12}, "speed"),  # was MemoryError, worker dead
        ):
            started = time.monotonic()
            ws.send(json.dumps({"type": "instruct", "trajectory": spec}))
            _, events = until_answer(ws)
            assert events[-1]["type"] == "error" and needle in events[-1]["message"], events
            assert time.monotonic() - started < 10
        # the same connection still generates
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 0.5}))
        frames, events = until_answer(ws)
        assert events[-1]["type"] == "done" and frames
    assert rss_peak_mb() - before < 150  # the refused walks allocated nothing of their size
    walk = tmp_path / "far.json"
    walk.write_text(json.dumps({"waypoints": [[0, 0], [2e7, 0]], "speed": 1}))  # was 4.3 GB, 20 s
    one_line_error(cli("generate", "--trajectory", walk, "--out", tmp_path / "o.npz"), "5000 m")
    assert not (tmp_path / "o.npz").exists()


# -- row 2: deep nesting ---------------------------------------------------------------------------


def test_row2_deep_nesting_is_refused_on_the_raw_text(make_server, cli, tmp_path):
    server = make_server(max_sessions=4)
    deep = "[" * 100_000 + "]" * 100_000
    with connect(server.url, open_timeout=10, max_size=2**24) as ws:
        ws.send('{"type": "ping", "t": ' + deep + "}")  # was RecursionError, close 1011
        _, events = until_answer(ws)
        assert events[-1]["type"] == "error" and "nests" in events[-1]["message"], events
        ws.send(json.dumps({"type": "ping", "t": 7}))
        _, events = until_answer(ws)
        assert events[-1] == {**events[-1], "type": "pong", "t": 7}
    path = tmp_path / "deep.json"
    path.write_text('{"positions": ' + deep + ', "fps": 5}')
    one_line_error(cli("generate", "--trajectory", path, "--out", tmp_path / "o.npz"), "nests")
    assert limits.json_depth('{"a": "[[[[[[", "b": [[1]]}') == 3  # brackets inside strings do not count


# -- rows 3 and 4: pacing and continuity under preemption ------------------------------------------


def test_rows3_4_switching_at_10_hz_for_10_s_keeps_pace_and_continuity(make_server):
    """100 instructions, one every 0.1 s: the stream never runs more than lead + one chunk ahead
    of real time (was 3.5 s ahead after 10 s: 404 frames for 300), and no joint moves 0.5 rad or
    more between frames, also at the first frames of each instruction."""
    lead = 0.15
    server = make_server(lead=lead, max_sessions=4)
    texts = ["wave the left hand", "raise the right arm and wave", "wave the right hand"]
    frames, events, ahead = [], [], []
    first = None
    with connect(server.url, open_timeout=10) as ws:
        start = time.monotonic()
        for i in range(100):
            ws.send(json.dumps({"type": "instruct", "text": texts[i % 3], "seconds": 3, "min_seconds": 1, "seed": i}))
            tick = start + 0.1 * (i + 1)
            while (left := tick - time.monotonic()) > 0:
                try:
                    message = ws.recv(timeout=left)
                except TimeoutError:
                    break
                if isinstance(message, bytes):
                    frame = unpack_frame(message)
                    now = time.monotonic()
                    first = now if first is None else first
                    ahead.append(frame.time - (now - first))
                    frames.append(frame)
                else:
                    events.append(json.loads(message))
    assert not [e for e in events if e["type"] == "error"], events
    assert sum(e["type"] == "started" for e in events) >= 20
    assert [f.seq for f in frames] == list(range(len(frames)))
    # lead + one chunk, plus the first frame's own transit (the server's clock starts earlier)
    assert max(ahead) <= lead + server.chunk_seconds + 0.1, max(ahead)
    q = np.stack([f.dof_pos for f in frames])
    jumps = np.abs(np.diff(q, axis=0)).max(axis=1)
    assert float(jumps.max()) < JUMP_BOUND, float(jumps.max())


def test_row4_the_seam_fades_a_far_first_frame_into_the_stream(generator):
    """The model may start a new instruction far from where the motion was (0.8 rad in one
    frame was measured): the seam cross-fades from the old motion's continuation, so the frames
    sent stay under the bound however far the new chunk starts."""
    server = StreamServer(generator, ServerConfig(port=0, max_sessions=1))
    session = Session(server, websocket=None, loop=None)
    old = np.zeros(29, dtype=np.float32)
    session._last_two = (old - 0.05, old)  # moving at 0.05 rad per frame
    new = np.full((8, 29), 1.2, dtype=np.float32)
    new[1:] += 0.8  # and a jump of 0.8 rad inside the new chunk
    session._start_seam(new)
    sent = [session._last_two[1]]
    for k in range(40):
        q = new[min(k, 7)]
        if session._seam is not None:
            q = session._seam.apply(q)
            if session._seam.done:
                session._seam = None
        sent.append(q)
    steps = np.abs(np.diff(np.stack(sent), axis=0)).max(axis=1)
    assert steps.max() < JUMP_BOUND, steps
    np.testing.assert_allclose(sent[-1], new[-1])  # after the fade: the new motion itself
    assert abs(float(sent[1][0]) - 0.035) < 1e-6  # first frame continues the old velocity (damped)


# -- row 5: Ctrl-C --------------------------------------------------------------------------------


def _interrupt(args: list[str], after: float) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).parent / "uniact"
    proc = subprocess.Popen([str(exe), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "COLUMNS": "160"})  # fmt: skip
    time.sleep(after)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    return subprocess.CompletedProcess(args, proc.returncode, out, err)


def test_row5_ctrl_c_in_generate_exits_130_and_leaves_no_file(tmp_path):
    walk = tmp_path / "long.json"  # 300 s of walking: long enough to be interrupted mid-generation
    walk.write_text(json.dumps({"positions": [[0.2 * i, 0.0] for i in range(1500)], "fps": 5}))
    out = tmp_path / "out.npz"
    result = _interrupt(["generate", "--trajectory", str(walk), "--out", str(out)], after=5.0)
    assert result.returncode == 130, (result.returncode, result.stdout, result.stderr)
    assert "interrupted" in result.stderr and "Traceback" not in result.stderr, result.stderr
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["long.json"]  # no partial, no temp


# -- row 6: uniact client exit codes -----------------------------------------------------------------


def test_row6_client_failures_exit_nonzero_with_one_line(make_server, cli, tmp_path):
    import soundfile as sf

    server = make_server(token="sekret", max_sessions=4)
    silent = tmp_path / "silent.wav"
    buffer = io.BytesIO()
    sf.write(buffer, np.zeros(16000 * 2, dtype=np.float32), 16000, format="WAV")
    silent.write_bytes(buffer.getvalue())
    one_line_error(cli("client", "--music", silent, "--url", server.url, "--token", "sekret", "--seconds", 2), "silent")
    one_line_error(cli("client", "--text", "wave", "--url", server.url, "--seconds", 2), "authentication")  # missing token
    one_line_error(cli("client", "--text", "wave", "--url", server.url, "--token", "wrong", "--seconds", 2), "wrong token")
    one_line_error(cli("client", "--text", "wave", "--url", "notaurl"), "--url")  # was a thread traceback
    one_line_error(cli("client", "--text", "wave", "--url", "ws://127.0.0.1:99999"), "--url")
    with socket.socket() as probe:  # a free port: nothing listens there
        probe.bind(("127.0.0.1", 0))
        nobody = f"ws://127.0.0.1:{probe.getsockname()[1]}"
    one_line_error(cli("client", "--text", "wave", "--url", nobody, "--seconds", 1), "cannot connect")
    for bad in ("nan", "inf", "0", "-1"):
        one_line_error(cli("client", "--text", "wave", "--url", server.url, "--seconds", bad), "--seconds")
    rc, out, err = cli("client", "--text", "wave the left hand", "--url", server.url, "--token", "sekret", "--seconds", 1)
    assert rc in (0, None) and "executed" in out, (rc, out, err)


def test_row6_ctrl_c_in_client_exits_130_and_keeps_its_recording(make_server, tmp_path):
    server = make_server(max_sessions=4)
    record = tmp_path / "run.npz"
    walk = tmp_path / "walk.json"  # a walk fixes the motion's length (no early end): 30 s to interrupt
    walk.write_text(json.dumps({"positions": [[0.2 * i, 0.0] for i in range(300)], "fps": 5}))
    result = _interrupt(["client", "--trajectory", str(walk), "--url", server.url, "--seconds", "30",
                         "--record", str(record)], after=5.0)  # fmt: skip
    assert result.returncode == 130, (result.returncode, result.stdout, result.stderr)
    assert "interrupted" in result.stderr
    assert MotionClip.load(record).num_frames > 0  # the executed part, written whole (atomically)


# -- row 7: serve options and "fps": true -------------------------------------------------------------


def test_row7_serve_options_are_validated_before_loading(cli, make_server):
    one_line_error(cli("serve", "--lead", "-1"), "--lead")  # was accepted, stalled after one frame
    one_line_error(cli("serve", "--lead", "nan"), "--lead")  # was: pacing silently off
    one_line_error(cli("serve", "--max-sessions", "0"), "--max-sessions")
    with pytest.raises(UniactInputError, match="temperature"):
        ServerConfig(temperature=-1).check()
    with pytest.raises(UniactInputError, match="temperature"):
        ServerConfig(temperature=float("nan")).check()
    assert ServerConfig(lead=float("inf")).check() is None  # documented: no pacing
    server = make_server(max_sessions=4)
    with connect(server.url, open_timeout=10) as ws:
        ws.send(json.dumps({"type": "instruct", "trajectory": {"positions": [[0, 0], [1, 0], [2, 0]], "fps": True}}))
        _, events = until_answer(ws)
        assert events[-1]["type"] == "error" and "fps" in events[-1]["message"], events


# -- rows 8, 9, 10: one line and exit 2 instead of tracebacks or wrong successes ---------------------------


def test_rows8_10_generate_refuses_bad_values_before_the_model_loads(cli, tmp_path):
    out = tmp_path / "o.npz"
    for content in ("[]", "42", '{"positions": [[0, 0], [1e300, 0]], "fps": 5}', '{"positions": [[0, 0], [1, 0]], "fps": 1e-9}'):
        walk = tmp_path / "walk.json"
        walk.write_text(content)
        one_line_error(cli("generate", "--trajectory", walk, "--out", out))
    for seconds in ("nan", "inf", "0", "-5"):  # 0 generated 6.4 s; -5 blamed the model
        one_line_error(cli("generate", "--text", "wave", "--seconds", seconds, "--out", out), "--seconds")
    for temperature in ("-1", "nan"):
        one_line_error(cli("generate", "--text", "wave", "--temperature", temperature, "--out", out), "--temperature")
    readonly = tmp_path / "ro"
    readonly.mkdir()
    readonly.chmod(0o555)
    one_line_error(cli("generate", "--text", "wave", "--out", readonly / "o.npz"), "read-only")
    one_line_error(cli("generate", "--text", "wave", "--out", tmp_path), "directory")
    one_line_error(cli("generate", "--text", "wave", "--out", "/proc/uniact.npz"), "/proc")
    assert not out.exists()


def test_rows8_9_track_and_render_refuse_bad_clips_and_policies(cli, tmp_path):
    from uniact_core.atomic import save_npz

    pair_fps = tmp_path / "pair.npz"
    save_npz(pair_fps, {"dof_pos": np.zeros((30, 29), np.float32), "fps": np.array([30.0, 30.0])})
    bare = tmp_path / "bare.npy"
    np.save(bare, np.zeros((30, 29), np.float32))
    slow = tmp_path / "slow.npz"  # fps 1e-3: track hung, 1e-9 asked for 32.7 TiB
    save_npz(slow, {"dof_pos": np.zeros((30, 29), np.float32), "fps": np.float64(1e-3)})
    good = tmp_path / "good.npz"
    WAVE.save(good)
    bomb = tmp_path / "bomb.npz"  # a header promising 664 MiB of joints: refused from the header alone
    with zipfile.ZipFile(bomb, "w") as archive:
        with archive.open("dof_pos.npy", "w") as member:
            np.lib.format.write_array_header_1_0(member, {"descr": "<f4", "fortran_order": False, "shape": (6_000_000, 29)})
            member.write(b"\0" * 64)
        archive.writestr("fps.npy", _npy(np.float64(30)))
    for clip, needle in ((pair_fps, "shape"), (bare, ".npy"), (slow, "fps"), (bomb, "MiB")):
        one_line_error(cli("render", clip, "--out", tmp_path / "r.gif"), needle)
        one_line_error(cli("track", clip, "--tracker", "pd", "--out", tmp_path / "t.npz"), needle)
    one_line_error(cli("render", good, "--out", tmp_path / "r.gif", "--fps", "1e9"), "--fps")  # was OOM-killed at 22.7 GB
    one_line_error(cli("render", good, "--out", tmp_path / "r.gif", "--fps", "0"), "--fps")
    garbage = tmp_path / "garbage.onnx"
    garbage.write_bytes(b"not a model")
    one_line_error(cli("track", good, "--tracker", "beyondmimic", "--policy", garbage, "--out", tmp_path / "t.npz"), "ONNX")
    one_line_error(cli("track", good, "--tracker", "beyondmimic", "--policy", tmp_path / "missing.onnx", "--out", tmp_path / "t.npz"))
    assert not (tmp_path / "t.npz").exists() and not (tmp_path / "r.gif").exists()


# -- row 11: admission control ----------------------------------------------------------------------


def test_row11_a_full_server_refuses_with_server_full(make_server, cli):
    server = make_server()  # no --max-sessions: measured
    assert server.capacity is not None and server.capacity.tokens_per_s > 0
    assert 1 <= server.max_sessions <= 64
    # As if the machine could stream 2.5 sessions in real time: 60% of that admits one.
    server.capacity = Capacity(2.5 * server.token_rate, server.token_rate)
    assert server.max_sessions == int(CAPACITY_HEADROOM * 2.5) == 1
    with connect(server.url, open_timeout=10) as first:
        first.send(json.dumps({"type": "ping", "t": 1}))
        assert json.loads(first.recv(timeout=10))["type"] == "pong"
        with connect(server.url, open_timeout=10) as second:
            event = json.loads(second.recv(timeout=10))
            assert event["type"] == "error" and event["message"].startswith("server full"), event
            with pytest.raises(ConnectionClosed):
                second.recv(timeout=10)
            assert second.close_code == 1013
        one_line_error(cli("client", "--text", "wave", "--url", server.url, "--seconds", 1), "server full")
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:
        time.sleep(0.05)
    with connect(server.url, open_timeout=10) as again:  # the slot is free again
        again.send(json.dumps({"type": "ping", "t": 2}))
        assert json.loads(again.recv(timeout=10))["type"] == "pong"


# -- row 12: minor ------------------------------------------------------------------------------------


def test_row12_no_server_paths_render_checked_first_readonly_output_kept(make_server, cli, tmp_path):
    root = tmp_path / "root"
    root.mkdir()
    (root / "bad.json").write_text("{broken")
    (root / "bad.npz").write_bytes(b"garbage")
    server = make_server(allowed_root=root, max_sessions=4)
    with connect(server.url, open_timeout=10) as ws:
        for message in ({"trajectory": {"path": "bad.json"}}, {"motion": {"path": "bad.npz"}}):
            ws.send(json.dumps({"type": "instruct", **message}))
            _, events = until_answer(ws)
            assert events[-1]["type"] == "error", events
            assert str(tmp_path) not in events[-1]["message"] and "bad." in events[-1]["message"], events
    started = time.monotonic()
    one_line_error(cli("generate", "--text", "wave", "--out", tmp_path / "o.npz", "--render", tmp_path / "o.xyz"), ".xyz")
    assert time.monotonic() - started < 30 and not (tmp_path / "o.npz").exists()  # refused before generating
    locked = tmp_path / "locked.npz"
    locked.write_bytes(b"keep me")
    locked.chmod(0o444)
    one_line_error(cli("generate", "--text", "wave", "--out", locked), "read-only")
    assert locked.read_bytes() == b"keep me"


# -- property-based: the instruction schema and the file loaders ----------------------------------------

NUMBERS = st.one_of(
    st.integers(-(10**30), 10**30), st.floats(allow_nan=True, allow_infinity=True), st.booleans(), st.none(),
    st.text(max_size=4), st.sampled_from([0, 1, 5, 30, 1e-12, 1e12, 1e300, -1]),
)  # fmt: skip
POINTS = st.one_of(st.lists(st.lists(NUMBERS, max_size=3), max_size=20), NUMBERS,
                   st.lists(st.lists(st.floats(-1e4, 1e4), min_size=2, max_size=2), min_size=2, max_size=40))  # fmt: skip
TRAJECTORY = st.one_of(
    st.fixed_dictionaries({"positions": POINTS, "fps": NUMBERS}, optional={"heading": NUMBERS}),
    st.fixed_dictionaries({"waypoints": POINTS, "speed": NUMBERS}),
    st.fixed_dictionaries({}, optional={"path": NUMBERS}),
    NUMBERS, st.lists(NUMBERS, max_size=3),
)  # fmt: skip
INSTRUCTION = st.fixed_dictionaries({}, optional={
    "text": st.one_of(st.text(max_size=40), NUMBERS), "trajectory": TRAJECTORY, "seconds": NUMBERS,
    "min_seconds": NUMBERS, "seed": NUMBERS, "music": st.one_of(NUMBERS, st.fixed_dictionaries({"base64": st.text(max_size=40)})),
    "motion": st.one_of(NUMBERS, st.fixed_dictionaries({"path": NUMBERS})),
})  # fmt: skip
REFUSED = (UniactError, ValueError, TypeError, KeyError, OverflowError)  # what the worker answers with an error event


@pytest.fixture(scope="module")
def offline_server(generator):
    return StreamServer(generator, ServerConfig(port=0, max_sessions=1))  # prepare() needs no socket


@settings(max_examples=150, deadline=3000, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(fields=INSTRUCTION)
def test_property_any_instruction_is_prepared_or_refused_in_one_line(offline_server, fields):
    before = rss_peak_mb()
    try:
        conditions, seconds, _, seed = offline_server.conditions.prepare(fields)
    except REFUSED as exc:
        assert "\n" not in str(exc).strip() and str(exc).strip(), repr(exc)
        assert not isinstance(exc, RecursionError)
    else:
        assert conditions and 0 < seconds <= 60 and seed >= 0
    assert rss_peak_mb() - before < 100


JSON_VALUES = st.recursive(st.none() | st.booleans() | st.floats(allow_nan=False) | st.text(max_size=5),
                           lambda children: st.lists(children, max_size=3) | st.dictionaries(st.text(max_size=3), children, max_size=3),
                           max_leaves=30)  # fmt: skip


@settings(max_examples=200, deadline=2000)
@given(value=JSON_VALUES, depth=st.integers(0, 5000))
def test_property_json_messages_parse_or_refuse_by_depth(value, depth):
    text = "[" * depth + json.dumps(value) + "]" * depth
    try:
        parsed = limits.loads_json(text)
    except UniactInputError as exc:
        assert "nests" in str(exc)
        assert limits.json_depth(text) > limits.MAX_JSON_DEPTH
    else:
        for _ in range(depth):
            parsed = parsed[0]
        assert parsed == value


CSV_CELLS = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.sampled_from(["", "x", "1e400", "-0"]),
                      st.integers(-(10**9), 10**9).map(str))  # fmt: skip


@settings(max_examples=150, deadline=3000)
@given(kind=st.sampled_from(["json", "json-text", "csv", "bytes"]), spec=TRAJECTORY, raw=st.binary(max_size=200),
       header=st.lists(st.sampled_from(["t", "x", "y", "speed", "z"]), max_size=4, unique=True),
       rows=st.lists(st.lists(CSV_CELLS, min_size=4, max_size=4), max_size=12))  # fmt: skip
def test_property_trajectory_files_load_or_fail_in_one_line(kind, spec, raw, header, rows):
    from uniact_core.plugins import get_registry

    tokenizer = get_registry().modality("trajectory")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / ("walk.csv" if kind == "csv" else "walk.json")
        if kind == "json":
            path.write_text(json.dumps(spec))
        elif kind == "csv":
            path.write_text(",".join(header) + "\n" + "\n".join(",".join(r[: len(header)]) for r in rows))
        else:
            path.write_bytes(raw if kind == "bytes" else json.dumps(spec).encode()[: len(raw)])
        before = rss_peak_mb()
        try:
            codes = tokenizer.encode(tokenizer.load(path))
        except UniactError as exc:  # the CLI prints these as one line, exit 2; anything else is a traceback
            assert "\n" not in str(exc).strip()
        else:
            assert codes.ndim == 1
        assert rss_peak_mb() - before < 100


ARRAYS = st.one_of(
    st.builds(np.zeros, st.sampled_from([(30, 29), (0, 29), (5, 3), (29,), (), (2,), (3, 29, 1)])),
    st.floats(allow_nan=True, allow_infinity=True).map(np.float64), st.sampled_from([np.array("x"), np.array([True]), np.int64(30)]),
)  # fmt: skip


@settings(max_examples=150, deadline=3000)
@given(members=st.dictionaries(st.sampled_from(["dof_pos", "fps", "meta", "root_pos", "root_quat"]), ARRAYS, max_size=5),
       rate=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([50.0, 1e-9, 1e9])))  # fmt: skip
def test_property_motion_files_load_or_fail_in_one_line(members, rate):
    from uniact_core.atomic import save_npz

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "clip.npz"
        save_npz(path, members)
        before = rss_peak_mb()
        try:
            MotionClip.load(path).resample(rate)
        except UniactError as exc:
            assert "\n" not in str(exc).strip()
        assert rss_peak_mb() - before < 100


def test_limits_refuse_booleans_and_non_finite_numbers():
    for bad in (True, float("nan"), float("inf"), "5", None, 10**400):
        with pytest.raises(UniactInputError):
            limits.number(bad, "x")
    assert limits.number(float("inf"), "lead", 0, None, allow_inf=True) == float("inf")
    with pytest.raises(UniactInputError, match="frames"):
        limits.resampled_frames(1e9, 50.0)


def test_condition_vectors_of_a_modality_that_gives_none_are_refused_before_training(cli, tmp_path):
    out = tmp_path / "g"
    args = ("train", "generator", "--data", tmp_path, "--out", out, "--steps", "1", "--condition-vector")
    one_line_error(cli(*args, "nonexistent"), "--condition-vector nonexistent", "no installed condition modality")
    one_line_error(cli(*args, "motion"), "--condition-vector motion", "gives no condition vector")
    assert not out.exists()


def test_boosts_must_be_whole_numbers_of_at_least_one(cli, tmp_path):
    out = tmp_path / "g"
    args = ("train", "generator", "--data", tmp_path, "--out", out, "--steps", "1")
    one_line_error(cli(*args, "--boost", "music=0"), "--boost", "whole number N >= 1, got music=0")
    one_line_error(cli(*args, "--data-boost", f"{tmp_path}=two"), "--data-boost", "whole number N >= 1")
    one_line_error(cli(*args, "--boost", "music"), "--boost takes NAME=VALUE, got 'music'")
    assert not out.exists()


# -- issue 33: the adversarial pass ------------------------------------------------------------------


def _closed(ws, timeout: float = 10.0) -> list[dict]:
    """Events up to the server closing the connection."""
    events = []
    deadline = time.monotonic() + timeout
    with pytest.raises(ConnectionClosed):
        while True:
            message = ws.recv(timeout=max(0.01, deadline - time.monotonic()))
            if isinstance(message, str):
                events.append(json.loads(message))
    return events


def test_issue33_row1_paths_the_os_refuses_are_errors_and_the_session_goes_on(make_server, tmp_path):
    root = tmp_path / "root"
    root.mkdir()
    (root / "loop_a").symlink_to(root / "loop_b")
    (root / "loop_b").symlink_to(root / "loop_a")
    server = make_server(allowed_root=root, max_sessions=1)
    long_name, long_path = "a" * 300 + ".json", "/".join(["d" * 200] * 25)  # a name over 255, a path over 4,096
    with connect(server.url, open_timeout=10) as ws:
        for field in ("trajectory", "motion"):
            for path, needle in ((long_name, "name too long"), (long_path, "name too long"), ("loop_a", "symlink loop")):
                ws.send(json.dumps({"type": "instruct", field: {"path": path}}))
                _, events = until_answer(ws)  # was: no answer, the session's worker dead
                assert events[-1]["type"] == "error" and needle in events[-1]["message"], events
                assert len(events[-1]["message"]) < 300 and str(tmp_path) not in events[-1]["message"], events
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 0.5}))
        frames, events = until_answer(ws)  # the same session still answers
        assert events[-1]["type"] == "done" and frames
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:
        time.sleep(0.05)
    with connect(server.url, open_timeout=10) as again:  # and its slot (capacity 1) is free once it left
        again.send(json.dumps({"type": "ping", "t": 1}))
        assert json.loads(again.recv(timeout=10))["type"] == "pong"


def test_issue33_row2_a_silent_connection_is_closed_and_frees_its_slot(make_server, cli, monkeypatch):
    import uniact_core.streaming.client as client_module
    from uniact_core.streaming.client import StreamClient

    server = make_server(max_sessions=1, idle_timeout=1.0)
    started = time.monotonic()
    with connect(server.url, open_timeout=10) as silent:  # sends nothing: held the only slot forever
        events = _closed(silent)
        assert 0.9 < time.monotonic() - started < 8
        assert silent.close_code == 1008 and "idle timeout" in silent.close_reason, (silent.close_code, silent.close_reason)
        assert events and events[-1]["type"] == "error" and "idle timeout" in events[-1]["message"], events
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:
        time.sleep(0.05)
    with connect(server.url, open_timeout=10) as ws:  # the slot is free; a stream longer than the timeout is not idle
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 2.5, "min_seconds": 2.5}))
        frames, events = until_answer(ws)
        assert events[-1]["type"] == "done" and len(frames) >= 75, events
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:
        time.sleep(0.05)
    monkeypatch.setattr(client_module, "KEEPALIVE_PERIOD", 0.3)
    with StreamClient(server.url, reconnect=False) as client:  # the library client pings while it waits
        time.sleep(2.5)
        assert not client.finished.is_set() and client.reconnects == 0
        client.instruct(text="wave the left hand", seconds=0.5)
        client.wait_event(lambda e: e["type"] == "done", 20)
        assert not [e for e in client.events if e["type"] in ("error", "pong")], list(client.events)
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:
        time.sleep(0.05)
    with connect(server.url + "/track?tracker=pd", open_timeout=30) as page:  # a viewer page gone silent
        events = _closed(page)
        assert page.close_code == 1008 and events[-1]["type"] == "error" and "idle timeout" in events[-1]["message"], events
    deadline = time.monotonic() + 5
    while server.sessions and time.monotonic() < deadline:  # its loopback stream's slot too
        time.sleep(0.05)
    assert not server.sessions
    for bad in ("0", "-1", "nan"):
        one_line_error(cli("serve", "--idle-timeout", bad), "--idle-timeout")
    assert ServerConfig(idle_timeout=float("inf")).check() is None  # never


def test_issue33_row3_render_strip_is_bounded(cli, tmp_path):
    good = tmp_path / "good.npz"
    WAVE.save(good)
    out = tmp_path / "s.png"
    exe = Path(sys.executable).parent / "uniact"  # a process of its own: 1000000 grew without bound
    result = subprocess.run([str(exe), "render", str(good), "--out", str(out), "--strip", "1000000"], capture_output=True,
                            text=True, timeout=120, check=False, env={**os.environ, "COLUMNS": "160"})  # fmt: skip
    one_line_error((result.returncode, result.stdout, result.stderr), "--strip")
    for strip in ("0", "-3"):  # 0 was taken for 1
        one_line_error(cli("render", good, "--out", out, "--strip", strip), "--strip")
    one_line_error(cli("render", good, "--out", out, "--strip", "64", "--size", "4096x4096"), "GiB")
    assert not out.exists()


def test_issue33_row4_track_refuses_deep_nesting_like_the_main_endpoint(make_server):
    server = make_server(max_sessions=4)
    deep = "[" * 100_000 + "]" * 100_000
    with connect(server.url + "/track?tracker=pd", open_timeout=30, max_size=2**24) as ws:
        ws.send('{"type": "ping", "t": ' + deep + "}")  # was RecursionError, close 1011
        _, events = until_answer(ws)
        assert events[-1]["type"] == "error" and "nests" in events[-1]["message"], events
        ws.send(json.dumps({"type": "ping", "t": 7}))
        _, events = until_answer(ws)
        assert events[-1] == {"type": "pong", "t": 7}, events


def test_issue33_row5_cli_paths_the_os_refuses_are_one_line_exit_2(cli, tmp_path):
    good = tmp_path / "good.npz"
    WAVE.save(good)
    long_name = tmp_path / ("a" * 300)
    long_path = tmp_path.joinpath(*["d" * 200] * 25)  # over 4,096
    out = tmp_path / "o.npz"
    for path in (long_name, long_path):
        for args in (("generate", "--music", path.with_suffix(".wav"), "--out", out),
                     ("generate", "--trajectory", path.with_suffix(".json"), "--out", out),
                     ("render", path.with_suffix(".npz"), "--out", tmp_path / "r.png"),
                     ("render", good, "--out", path.with_suffix(".png")),
                     ("client", "--music", path.with_suffix(".wav"), "--url", "ws://127.0.0.1:9")):  # fmt: skip
            line = one_line_error(cli(*args), "name too long")  # was a traceback, exit 1
            assert len(line) < 200, line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.npz"]


def test_issue33_row6_a_token_with_a_lone_surrogate_is_refused_1008(make_server):
    server = make_server(token="sekret", max_sessions=4)
    for token in ("\ud800", "sekret\udcff"):
        with connect(server.url, open_timeout=10) as ws:
            ws.send(json.dumps({"type": "auth", "token": token}))  # json.dumps escapes it: "\ud800" on the wire
            events = _closed(ws)
            assert ws.close_code == 1008, (ws.close_code, ws.close_reason)  # was 1011 (UnicodeEncodeError)
            assert events[-1]["type"] == "error" and "wrong token" in events[-1]["message"], events
    with connect(server.url, open_timeout=10) as ws:  # the server still authenticates
        ws.send(json.dumps({"type": "auth", "token": "sekret"}))
        assert json.loads(ws.recv(timeout=10))["ok"] is True


def test_issue33_row7_playhead_reports_cannot_push_motion_past_real_time(make_server):
    """A client reporting ``playhead 1e308`` every 5 ms got motion at 2.9x real time: a report
    may hold the server back, never move it past what real time allows (plus the lead)."""
    lead = 0.15
    server = make_server(lead=lead, max_sessions=4)
    frames, ahead = [], []
    first = None
    with connect(server.url, open_timeout=10) as ws:
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 8, "min_seconds": 8}))
        stop = time.monotonic() + 3.0
        while time.monotonic() < stop:
            ws.send(json.dumps({"type": "playhead", "t": 1e308}))
            try:
                message = ws.recv(timeout=0.005)
            except TimeoutError:
                continue
            if isinstance(message, bytes):
                frame = unpack_frame(message)
                now = time.monotonic()
                first = now if first is None else first
                ahead.append(frame.time - (now - first))
                frames.append(frame)
            else:
                assert json.loads(message)["type"] != "error", message
    assert len(frames) > 30
    assert max(ahead) <= lead + server.chunk_seconds + 0.1, max(ahead)


def test_issue33_row8_undecodable_music_is_one_line_without_warnings(tmp_path):
    from conftest import run_cli

    bad = tmp_path / "notaudio.wav"
    bad.write_text("this is not audio\n")
    result = run_cli("generate", "--music", str(bad), "--out", str(tmp_path / "o.npz"))
    one_line_error((result.returncode, result.stdout, result.stderr), "cannot decode audio")  # was 5 warning lines first
    assert "Warning" not in result.stderr and not (tmp_path / "o.npz").exists(), result.stderr


def test_issue33_row9_audio_decode_errors_carry_no_object_reprs(make_server, tmp_path):
    import base64

    root = tmp_path / "root"
    root.mkdir()
    (root / "bad.wav").write_bytes(b"RIFF....WAVEgarbage" * 50)
    server = make_server(allowed_root=root, max_sessions=4)
    with connect(server.url, open_timeout=10) as ws:
        for music in ({"base64": base64.b64encode(b"RIFF....WAVEgarbage" * 50).decode()}, {"path": "bad.wav"}):
            ws.send(json.dumps({"type": "instruct", "music": music}))
            _, events = until_answer(ws)
            message = events[-1]["message"]
            assert events[-1]["type"] == "error" and "decode" in message, events
            assert " at 0x" not in message and "<_io" not in message and "Error:" not in message, message  # was <_io.BytesIO object at 0x7f...>
