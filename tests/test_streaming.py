"""The motion streaming server and client (uniact_core.streaming), on loopback only.

Real servers on ephemeral 127.0.0.1 ports and real ``websockets`` clients. Everything is bounded
in count and time for a shared 2-core machine: the concurrency test runs 20 clients for a few
seconds (not the 30 s of a soak test), the switching test 3 s at 10 instructions per second.
"""

from __future__ import annotations

import base64
import itertools
import json
import socket
import threading
import time

import numpy as np
import pytest
from websockets.sync.client import connect

from uniact_core.errors import UniactInputError
from uniact_core.streaming.client import MotionCache, Player, StreamClient
from uniact_core.streaming.config import ServerConfig
from uniact_core.streaming.protocol import FRAME_HEADER, pack_frame, unpack_frame
from uniact_core.streaming.server import StreamServer

JUMP_BOUND = 0.5  # rad, largest joint change between consecutive 30 fps frames while switching


@pytest.fixture(scope="module")
def shared_server(generator):
    server = StreamServer(generator, ServerConfig(port=0, lead=float("inf"), queue_size=16, max_message_bytes=64 * 1024))
    server.start_in_thread()
    yield server
    server.shutdown()


def collect(ws, until_done: int = 1, timeout: float = 20.0):
    """Receive until ``until_done`` done/error events: (frames, events)."""
    frames, events = [], []
    deadline = time.monotonic() + timeout
    finished = 0
    while finished < until_done:
        left = deadline - time.monotonic()
        assert left > 0, f"timed out; events so far: {events}"
        message = ws.recv(timeout=left)
        if isinstance(message, bytes):
            frames.append(unpack_frame(message))
        else:
            event = json.loads(message)
            events.append(event)
            if event["type"] in ("done", "error"):
                finished += 1
    return frames, events


def test_frame_roundtrip():
    q = np.linspace(-1, 1, 29).astype(np.float32)
    data = pack_frame(7, 7 / 30, q, 1)
    assert len(data) == FRAME_HEADER.size + 29 * 4
    frame = unpack_frame(data)
    assert frame.seq == 7 and frame.time == pytest.approx(7 / 30) and frame.starts_instruction
    np.testing.assert_array_equal(frame.dof_pos, q)
    with pytest.raises(ValueError):
        unpack_frame(b"XX" + data[2:])


def test_instruct_streams_contiguous_frames(shared_server):
    with connect(shared_server.url, open_timeout=5) as ws:
        ws.send(json.dumps({"type": "ping", "t": 1}))
        assert json.loads(ws.recv(timeout=5)) ["type"] == "pong"
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 2, "min_seconds": 2}))
        frames, events = collect(ws)
    kinds = [e["type"] for e in events]
    assert kinds == ["started", "done"], events
    assert events[0]["id"] == events[1]["id"] and events[0]["first_seq"] == 0
    assert len(frames) == 60  # 2 s at 30 fps (min_seconds forbids an early <EOM>)
    assert [f.seq for f in frames] == list(range(len(frames)))
    assert frames[0].starts_instruction and not any(f.starts_instruction for f in frames[1:])
    assert all(f.dof_pos.shape == (29,) and np.isfinite(f.dof_pos).all() for f in frames)
    np.testing.assert_allclose([f.time for f in frames], np.arange(len(frames)) / 30)
    assert events[1]["timing"]["first_token_ms"] > 0


def test_twenty_concurrent_clients(make_server):
    """20 clients stream 5 s of motion at once (~6 s wall, paced at real time; a bounded stand-in
    for a 30 s soak): each gets its own contiguous,
    in-order sequence and the per-session queues never exceed their bound."""
    server = make_server(lead=0.5, queue_size=8, max_sessions=20)  # concurrency, not admission (tests/test_bad_inputs.py)
    results: dict[int, list] = {}
    errors: list[BaseException] = []

    def client(i: int) -> None:
        try:
            with connect(server.url, open_timeout=10) as ws:
                ws.send(json.dumps({"type": "instruct", "text": "wave the right hand", "seconds": 5, "min_seconds": 5, "seed": i}))
                frames, events = collect(ws, timeout=40)
                results[i] = [frames, events]
        except BaseException as exc:  # noqa: BLE001 - reported below, from the main thread
            errors.append(exc)

    threads = [threading.Thread(target=client, args=(i,)) for i in range(20)]
    for t in threads:
        t.start()
    peak_sessions = 0
    deadline = time.monotonic() + 45
    while any(t.is_alive() for t in threads) and time.monotonic() < deadline:
        peak_sessions = max(peak_sessions, len(server.sessions))
        for s in list(server.sessions.values()):
            assert s.queue.qsize() <= 8
        time.sleep(0.05)
    for t in threads:
        t.join(1)
    assert not errors, errors
    assert len(results) == 20 and peak_sessions >= 2
    for frames, events in results.values():
        assert events[-1]["type"] == "done", events
        assert [f.seq for f in frames] == list(range(150))
    assert server.stats["max_queue"] <= 8
    time.sleep(0.5)
    assert not server.sessions  # every session freed


def test_switching_ten_per_second_is_continuous(make_server):
    """10 new instructions per second for 3 s: no crash, every switch continues from the last
    motion tokens through the same decoder, so consecutive frames differ by < JUMP_BOUND rad."""
    server = make_server(lead=0.3)
    texts = ["wave the left hand", "raise the right arm and wave", "wave the right hand"]
    frames, events = [], []
    with connect(server.url, open_timeout=5) as ws:
        start = time.monotonic()
        for i in range(30):
            ws.send(json.dumps({"type": "instruct", "text": texts[i % 3], "seconds": 3, "min_seconds": 1, "seed": i}))
            tick = start + 0.1 * (i + 1)
            while (left := tick - time.monotonic()) > 0:
                try:
                    message = ws.recv(timeout=left)
                except TimeoutError:
                    break
                (frames.append(unpack_frame(message)) if isinstance(message, bytes) else events.append(json.loads(message)))
        ws.send(json.dumps({"type": "stop"}))
        ws.send(json.dumps({"type": "ping"}))
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            message = ws.recv(timeout=5)
            if isinstance(message, bytes):
                frames.append(unpack_frame(message))
            elif (event := json.loads(message))["type"] == "pong":
                break
            else:
                events.append(event)
    assert not [e for e in events if e["type"] == "error"], events
    assert sum(e["type"] == "started" for e in events) >= 5
    assert any(e.get("reason") == "preempted" for e in events)
    assert len(frames) > 10
    assert [f.seq for f in frames] == list(range(len(frames)))
    q = np.stack([f.dof_pos for f in frames])
    jump = float(np.abs(np.diff(q, axis=0)).max())
    assert jump < JUMP_BOUND, jump


def test_a_slow_client_does_not_pile_up_motion(make_server):
    """A control loop playing at half speed: with playhead reports the server keeps its lead over
    what was really played; without them (real-time estimate) the cache grows by 0.5 s each second."""
    lead = 0.3

    def pending_after(seconds: float, report: bool) -> float:
        server = make_server(lead=lead)
        client = StreamClient(server.url, report_playhead=report).start()
        try:
            client.instruct(text="wave the left hand", seconds=30, min_seconds=30, seed=0)
            client.wait_event(lambda e: e.get("type") == "started", 20)
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                client.cache.read(0.01)  # one 20 ms tick plays 10 ms of stream
                time.sleep(0.02)
            return client.cache.pending_seconds()
        finally:
            client.close()

    assert pending_after(3.0, report=False) > lead + 0.8  # the estimate ran ~1.5 s ahead of the playhead
    assert pending_after(3.0, report=True) < lead + 0.25  # lead + a report period + a chunk in flight


def test_bad_playhead_reports_are_refused(shared_server):
    with connect(shared_server.url, open_timeout=5) as ws:
        for bad in ("soon", -1, float("nan"), True):
            ws.send(json.dumps({"type": "playhead", "t": bad}))
            event = json.loads(ws.recv(timeout=5))
            assert event["type"] == "error" and "playhead" in event["message"], event
        ws.send(json.dumps({"type": "playhead", "t": 1.5}))  # accepted silently
        ws.send(json.dumps({"type": "ping", "t": 1}))
        assert json.loads(ws.recv(timeout=5))["type"] == "pong"


def test_killed_client_frees_session_others_unaffected(make_server):
    server = make_server(lead=0.3)
    with connect(server.url, open_timeout=5) as other:
        other.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 3, "min_seconds": 3}))
        victim = connect(server.url, open_timeout=5).__enter__()
        victim.send(json.dumps({"type": "instruct", "text": "wave the right hand", "seconds": 3, "min_seconds": 3}))
        while not isinstance(victim.recv(timeout=10), bytes):
            continue  # skip JSON events until the first binary motion frame
        assert len(server.sessions) == 2
        victim_session = max(server.sessions.values(), key=lambda s: s.id)
        victim.socket.shutdown(socket.SHUT_RDWR)  # abrupt: no closing handshake
        victim.socket.close()
        killed = time.monotonic()
        while (len(server.sessions) > 1 or victim_session.thread.is_alive()) and time.monotonic() - killed < 1.0:
            time.sleep(0.02)
        assert len(server.sessions) == 1 and not victim_session.thread.is_alive(), "session not freed within 1 s"
        frames, events = collect(other, timeout=20)
    assert events[-1]["type"] == "done"
    assert [f.seq for f in frames] == list(range(90))


def _error_after(ws, payload) -> dict:
    ws.send(payload)
    while True:
        message = ws.recv(timeout=15)
        if isinstance(message, str) and (event := json.loads(message))["type"] in ("error", "done"):
            return event


def test_violations_answered_with_error_and_server_keeps_serving(shared_server, tmp_path):
    import io

    import soundfile as sf

    with connect(shared_server.url, open_timeout=5, max_size=2**22) as ws:
        cases = {
            "malformed": "{not json",
            "unknown": json.dumps({"type": "dance"}),
            "oversized": json.dumps({"type": "instruct", "text": "x" * (70 * 1024)}),
            "long text": json.dumps({"type": "instruct", "text": "wave " * 300}),
            "corrupt audio": json.dumps({"type": "instruct", "music": {"base64": base64.b64encode(b"RIFF....WAVEgarbage" * 50).decode()}}),
            "nan trajectory": '{"type": "instruct", "trajectory": {"positions": [[0, 0], [NaN, 1], [2, 2]], "fps": 5}}',
            "outside root": json.dumps({"type": "instruct", "motion": {"path": "../../etc/passwd"}}),
            "bad seconds": json.dumps({"type": "instruct", "text": "wave", "seconds": -1}),
            "binary": b"\x00\x01",
        }
        buffer = io.BytesIO()
        sf.write(buffer, np.zeros(15360 * 130, dtype=np.float32), 15360, format="WAV")
        cases["too long audio"] = json.dumps({"type": "instruct", "music": {"base64": base64.b64encode(buffer.getvalue()).decode()}})
        answers = {}
        for name, payload in cases.items():
            if name == "too long audio":
                continue  # exceeds the 64 KiB test limit: covered by its own server below
            event = _error_after(ws, payload)
            assert event["type"] == "error", (name, event)
            assert event["message"], name
            answers[name] = event["message"]
        assert "malformed JSON" in answers["malformed"]
        assert "unknown message type" in answers["unknown"]
        assert "exceeds the limit" in answers["oversized"]
        assert "characters" in answers["long text"]
        assert "decode" in answers["corrupt audio"]
        assert "NaN" in answers["nan trajectory"]
        assert "file paths are disabled" in answers["outside root"] or "outside" in answers["outside root"]
        # still serving on the same connection
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 0.5}))
        frames, events = collect(ws)
        assert events[-1]["type"] == "done" and frames


def test_paths_confined_to_allowed_root_and_audio_limit(make_server, tmp_path):
    import io

    import soundfile as sf

    root = tmp_path / "root"
    root.mkdir()
    (tmp_path / "secret.json").write_text(json.dumps({"positions": [[0, 0], [1, 0]], "fps": 5}))
    (root / "walk.json").write_text(json.dumps({"waypoints": [[0, 0], [2, 0], [2, 2]], "speed": 1.0}))
    server = make_server(allowed_root=root, max_audio_seconds=5, lead=float("inf"))
    buffer = io.BytesIO()
    sf.write(buffer, 0.1 * np.sin(np.arange(15360 * 6) / 10).astype(np.float32), 15360, format="WAV")
    with connect(server.url, open_timeout=5) as ws:
        event = _error_after(ws, json.dumps({"type": "instruct", "trajectory": {"path": "../secret.json"}}))
        assert event["type"] == "error" and "outside the allowed root" in event["message"]
        event = _error_after(ws, json.dumps({"type": "instruct", "music": {"base64": base64.b64encode(buffer.getvalue()).decode()}}))
        assert event["type"] == "error" and "limit is 5 s" in event["message"]
        ws.send(json.dumps({"type": "instruct", "trajectory": {"path": "walk.json"}, "seconds": 1}))
        frames, events = collect(ws)
        assert [e["type"] for e in events] == ["started", "done"] and frames


def test_token_required_and_checked(make_server):
    with pytest.raises(UniactInputError):
        ServerConfig(host="0.0.0.0").check()
    server = make_server(token="s3cret", lead=float("inf"))
    with connect(server.url, open_timeout=5) as ws:  # wrong first-message token
        ws.send(json.dumps({"type": "auth", "token": "wrong"}))
        event = json.loads(ws.recv(timeout=5))
        assert event["type"] == "error" and "wrong token" in event["message"]
    with connect(server.url, open_timeout=5, additional_headers={"Authorization": "Bearer nope"}) as ws:
        event = json.loads(ws.recv(timeout=5))
        assert event["type"] == "error" and "wrong token" in event["message"]
    with connect(server.url, open_timeout=5) as ws:  # no auth at all: instruct refused
        ws.send(json.dumps({"type": "instruct", "text": "wave"}))
        event = json.loads(ws.recv(timeout=5))
        assert event["type"] == "error" and "authentication required" in event["message"]
    with connect(server.url, open_timeout=5) as ws:  # first-message auth
        ws.send(json.dumps({"type": "auth", "token": "s3cret"}))
        assert json.loads(ws.recv(timeout=5))["ok"] is True
        ws.send(json.dumps({"type": "ping"}))
        assert json.loads(ws.recv(timeout=5))["type"] == "pong"
    with StreamClient(server.url, token="s3cret") as client:  # header auth, library client
        client.instruct(text="wave the left hand", seconds=0.5)
        client.wait_event(lambda e: e["type"] == "done", 20)
        assert client.cache.received > 0


# -- the client's 50 Hz motion cache --------------------------------------------------------------


def test_cache_interpolates_by_frame_time():
    cache = MotionCache()
    for seq in range(4):
        cache.push(seq, seq / 30, np.full(29, float(seq), dtype=np.float32))
    expected = [0.0, 0.6, 1.2, 1.8, 2.4, 3.0]  # 20 ms ticks over 30 fps frames: value = 30 * t
    got = [cache.read(0.02)[0][0] for _ in expected]
    np.testing.assert_allclose(got, expected, atol=1e-5)
    assert cache.underruns == 0
    q, seq, underrun = cache.read(0.02)  # past the newest frame: hold it, count it
    assert underrun and seq == 3 and q[0] == pytest.approx(3.0) and cache.underruns == 1
    cache.push(4, 4 / 30, np.full(29, 4.0, dtype=np.float32))  # a late frame is played, not lost
    q, seq, underrun = cache.read(0.02)
    assert not underrun and seq == 4 and q[0] == pytest.approx(3.6, abs=1e-5)
    cache.push(6, 6 / 30, np.zeros(29, dtype=np.float32))
    assert cache.gaps == 1


def test_player_ticks_are_drift_free_and_count_underruns():
    cache = MotionCache()
    cache.push(0, 0.0, np.zeros(29, dtype=np.float32))
    feeder_stop = threading.Event()

    def feed() -> None:  # 30 fps for the first second, then nothing: underruns
        for seq in range(1, 31):
            if feeder_stop.wait(1 / 30):
                return
            cache.push(seq, seq / 30, np.full(29, seq / 30, dtype=np.float32))

    feeder = threading.Thread(target=feed)
    feeder.start()
    executed = []
    player = Player(cache, lambda q, info: executed.append(q))
    player.run(seconds=2.0)
    feeder_stop.set()
    feeder.join()
    # Drift-free: ticks stay on the start + k * 20 ms grid. A tick the machine stalls past five
    # periods is skipped (counted), not shifted, so count and spacing hold under load too.
    scheduled = len(player.tick_times) + player.skipped
    assert 98 <= scheduled <= 101
    span = player.tick_times[-1] - player.tick_times[0]
    assert abs(span / (scheduled - 1) - 0.02) < 0.001, (span, scheduled, player.skipped)
    assert cache.underruns > 30  # the second half had no new frames
    assert executed[-1][0] == pytest.approx(1.0)  # held the last frame


# -- issue 16: preempting in place, adaptive lead ------------------------------------------------


def test_decoder_state_rewinds_to_a_chunk_boundary(generator):
    """The server keeps the causal decoder's state per chunk: restoring one and pushing the same
    tokens gives the same frames as the first time (what a cut relies on)."""
    decoder = generator.vocab.tokenizer(generator.spec.target_modality).stream_decoder()
    decoder.push([1, 2])
    state = decoder.state()
    first = decoder.push([3, 4])
    decoder.push([5, 6])
    decoder.restore(state)
    np.testing.assert_array_equal(decoder.push([3, 4]), first)


def test_cache_cut_replaces_unplayed_frames_and_counts_late_ones():
    cache = MotionCache()
    for seq in range(10):
        cache.push(seq, seq / 30, np.full(29, float(seq), dtype=np.float32))
    cache.read(0.02)
    cache.read(0.1)  # cursor at 0.1 s: frames 0..3 played or under way
    cache.push(6, 6 / 30, np.full(29, -6.0, dtype=np.float32), starts_instruction=True, cut=True)
    assert cache.replaced == 4 and cache.gaps == 0 and cache.late_cuts == 0  # 6..9 replaced
    cache.push(7, 7 / 30, np.full(29, -7.0, dtype=np.float32))
    assert cache.gaps == 0 and len(cache) == 8
    seqs = [cache.read(0.02)[1] for _ in range(10)]
    assert seqs == sorted(seqs) and seqs[-1] == 7 and cache.read(0.02)[0][0] == pytest.approx(-7.0)
    cache.push(2, 2 / 30, np.zeros(29, dtype=np.float32), cut=True)  # behind the cursor: too late
    assert cache.late_cuts == 1


def _play_and_switch(server, instructions: int, interval: float, cut: bool = True):
    """A real client whose cache is played at 50 Hz while new instructions come every ``interval``:
    (played (seq, q) per tick, events, per-instruction (sent, first tick playing it), client);
    ``client.max_pending`` is the most motion the cache held unplayed."""
    client = StreamClient(server.url).start()
    client.max_pending = 0.0
    played, firsts = [], []
    texts = ["wave the left hand", "raise the right arm and wave", "wave the right hand"]
    try:
        client.instruct(text=texts[0], seconds=30, min_seconds=30, seed=0, cut=cut)
        client.wait_event(lambda e: e.get("type") == "started", 20)
        next_tick = time.monotonic()
        next_switch, i, waiting = next_tick + 1.0, 0, None
        while i < instructions or waiting is not None:
            next_tick += 0.02
            time.sleep(max(0.0, next_tick - time.monotonic()))
            q, seq, _ = client.cache.read(0.02)
            if q is not None:
                played.append((seq, q))
                client.max_pending = max(client.max_pending, client.cache.pending_seconds())
            if waiting is not None:
                sent, started = waiting
                if started is None:
                    started = next((e for e in list(client.events) if e.get("type") == "started" and e["_recv"] >= sent), None)
                    waiting = (sent, started)
                if started is not None and seq is not None and seq >= started["first_seq"] and started["first_seq"] in client.cache.instruction_starts:
                    firsts.append((sent, time.monotonic(), started))
                    waiting = None
            if i < instructions and time.monotonic() >= next_switch and waiting is None:
                i += 1
                waiting = (client.instruct(text=texts[i % 3], seconds=30, min_seconds=30, seed=i, cut=cut), None)
                next_switch = time.monotonic() + interval
    finally:
        client.close()
    return played, list(client.events), firsts, client


def test_preempting_in_place_replaces_the_cached_lead(make_server):
    """With "cut": the new instruction's frames replace what the cache holds beyond the cut, so
    it plays after about the lead instead of after the lead and the chunk in flight; what is
    played stays contiguous and continuous."""
    server = make_server(lead=0.3, adaptive_lead=False, max_sessions=4)
    played, events, firsts, client = _play_and_switch(server, instructions=5, interval=0.6)
    assert not [e for e in events if e["type"] == "error"], events
    started = [e for e in events if e["type"] == "started"][1:]
    # An instruction that lands while generation is refilling the lead finds nothing beyond the cut
    # (seen in about a third of the runs on a 2-core machine, once per run): most must replace.
    assert len(started) == 5 and sum(e["replaced"] > 0 for e in started) >= 4, started
    assert client.cache.replaced > 0 and client.cache.late_cuts == 0 and client.cache.gaps == 0
    seqs = [s for s, _ in played]
    assert all(b - a in (0, 1) for a, b in itertools.pairwise(seqs)), seqs  # 20 ms ticks over 33 ms frames: none skipped
    q = np.stack([q for _, q in played])
    assert float(np.abs(np.diff(q, axis=0)).max()) < JUMP_BOUND
    # played within the lead (0.3 s) + the first chunk's production + a few ticks, well before
    # the 0.3 s + one chunk (0.27 s here) that a queued instruction waits
    delays = [played_at - sent for sent, played_at, _ in firsts]
    assert len(delays) == 5 and max(delays) < 0.3 + 0.2, delays


def test_switching_in_place_ten_per_second_stays_seamless_and_paced(make_server):
    """Preempting in place at 10 Hz for 3 s (adaptive lead): the played stream stays contiguous
    and under the jump bound, the client never holds more than lead + one chunk ahead."""
    lead = 0.15
    server = make_server(lead=lead, max_sessions=4)
    played, events, _, client = _play_and_switch(server, instructions=30, interval=0.1)
    assert not [e for e in events if e["type"] == "error"], events
    assert sum(e["type"] == "started" for e in events) >= 20
    assert client.cache.gaps == 0 and client.cache.late_cuts == 0
    seqs = [s for s, _ in played]
    assert all(b - a in (0, 1) for a, b in itertools.pairwise(seqs)), seqs
    q = np.stack([q for _, q in played])
    assert float(np.abs(np.diff(q, axis=0)).max()) < JUMP_BOUND
    # the pacing bound of tests/test_bad_inputs.py rows 3/4: lead + one chunk, plus a report period
    assert client.max_pending <= lead + server.chunk_seconds + 0.1, client.max_pending


def test_cut_must_be_a_boolean(shared_server):
    with connect(shared_server.url, open_timeout=5) as ws:
        ws.send(json.dumps({"type": "instruct", "text": "wave", "cut": "yes"}))
        event = json.loads(ws.recv(timeout=5))
    assert event["type"] == "error" and '"cut"' in event["message"]


def test_adaptive_lead_follows_the_measured_production_time():
    from uniact_core.streaming.pacing import MARGIN, MIN_SAMPLES, SAFETY, AdaptiveLead

    lead = AdaptiveLead(0.15)
    for _ in range(MIN_SAMPLES - 1):
        lead.add(0.01)
    assert lead.value == 0.15  # too few samples: the ceiling
    lead.add(0.01)
    assert lead.value == pytest.approx(max(0.06, SAFETY * 0.01 + MARGIN))  # the floor here
    for _ in range(50):
        lead.add(0.05)
    assert lead.value == pytest.approx(SAFETY * 0.05 + MARGIN)  # 1.5 x p99 + margin
    lead.add(1.0)
    assert lead.value == 0.15  # never above the ceiling
    assert AdaptiveLead(float("inf")).value == float("inf")
    fixed = AdaptiveLead(0.2, floor=0.2)
    for _ in range(100):
        fixed.add(0.001)
    assert fixed.value == 0.2


# -- stop: act now, settle, rest -----------------------------------------------------------------


def test_stop_cuts_the_queued_lead_settles_and_rests(make_server):
    """A stop voids the motion queued ahead of the playhead (with a 0.5 s lead, most of it), the
    robot decelerates from where it is and then holds one pose, without counting underruns; a
    new instruction then starts from that pose. What is played stays one seamless stream."""
    from uniact_core.streaming.seam import SETTLE_FRAMES

    server = make_server(lead=0.5, adaptive_lead=False, max_sessions=4)
    client = StreamClient(server.url).start()
    played = []  # (seq, q, underrun) per 50 Hz tick
    marks = {}
    try:
        client.instruct(text="wave the left hand", seconds=30, min_seconds=30, seed=0)
        client.wait_event(lambda e: e.get("type") == "started", 20)
        next_tick = time.monotonic()
        phase_end = next_tick + 1.5
        for phase in ("playing", "stopping", "resumed"):
            while time.monotonic() < phase_end:
                next_tick += 0.02
                time.sleep(max(0.0, next_tick - time.monotonic()))
                q, seq, underrun = client.cache.read(0.02)
                if q is not None:
                    played.append((seq, q, underrun))
            if phase == "playing":
                marks["playing"], marks["held"] = played[-1][0], client.cache.last_seq
                client.stop_motion()
                phase_end = time.monotonic() + 1.5
            elif phase == "stopping":
                marks["resting"], marks["rest_ticks"], marks["frames"] = client.cache.resting(), len(played), dict(client.cache.held())
                client.instruct(text="wave the right hand", seconds=30, min_seconds=30, seed=1)
                phase_end = time.monotonic() + 1.0
    finally:
        client.close()
    events = list(client.events)
    assert not [e for e in events if e["type"] == "error"], events
    stopped = next(e for e in events if e["type"] == "stopped")
    done = next(e for e in events if e["type"] == "done")
    assert done["reason"] == "stopped" and stopped["id"] == done["id"]
    # the cut: after the frame playing when the stop was sent, before the newest one queued
    assert marks["playing"] < stopped["first_seq"] < marks["held"], (marks, stopped)
    assert client.cache.replaced >= stopped["replaced"] > 0 and client.cache.late_cuts == 0 and client.cache.gaps == 0
    rest = stopped["rest_seq"]
    assert rest == stopped["first_seq"] + SETTLE_FRAMES - 1 and marks["resting"]
    assert done["next_seq"] == rest + 1
    # at rest: every tick plays the same pose and none is an underrun
    resting = [(q, u) for seq, q, u in played[: marks["rest_ticks"]] if seq == rest]
    assert len(resting) > 10 and not any(u for _, u in resting)
    # (the tick entering the rest frame interpolates between two equal frames: rounding only)
    np.testing.assert_allclose(np.stack([q for q, _ in resting]), np.broadcast_to(resting[-1][0], (len(resting), 29)), atol=1e-6)
    # the settle decelerates from the frame before the cut to a standstill: each step smaller than
    # the one before, the last one zero
    frames = marks["frames"]
    steps = [float(np.abs(frames[s + 1] - frames[s]).max()) for s in range(stopped["first_seq"] - 1, rest)]
    assert all(b <= a + 1e-6 for a, b in itertools.pairwise(steps[1:])) and steps[-1] == 0.0, steps
    # one stream throughout: contiguous played sequence numbers, no jump; the new instruction moves
    seqs = [s for s, _, _ in played]
    assert all(b - a in (0, 1) for a, b in itertools.pairwise(seqs)), seqs
    q = np.stack([q for _, q, _ in played])
    assert float(np.abs(np.diff(q, axis=0)).max()) < JUMP_BOUND
    assert seqs[-1] > rest + 10 and client.cache.rests == 1


def test_stop_without_cut_settles_after_the_queued_frames(make_server):
    """A client that never asked for cuts (protocol version 1 behaviour) keeps every frame sent: the
    settle follows them, sequence numbers never repeat, the last frame rests; stopping again at
    rest, or before any motion, sends no frame; a non-boolean cut is refused."""
    server = make_server(lead=0.3, adaptive_lead=False)
    with connect(server.url, open_timeout=5) as ws:
        ws.send(json.dumps({"type": "stop", "cut": "now"}))
        assert json.loads(ws.recv(timeout=5))["type"] == "error"
        ws.send(json.dumps({"type": "stop"}))
        first = json.loads(ws.recv(timeout=5))
        assert first["type"] == "stopped" and first["rest_seq"] is None and first["first_seq"] == 0
        ws.send(json.dumps({"type": "instruct", "text": "wave the left hand", "seconds": 10, "min_seconds": 10}))
        frames, events = [], []
        deadline = time.monotonic() + 20
        while len(frames) < 30:
            assert time.monotonic() < deadline
            message = ws.recv(timeout=10)
            (frames.append(unpack_frame(message)) if isinstance(message, bytes) else events.append(json.loads(message)))
        ws.send(json.dumps({"type": "stop"}))
        more, more_events = collect(ws, timeout=20)  # until the stopped instruction's done
        ws.send(json.dumps({"type": "stop"}))
        again = json.loads(ws.recv(timeout=5))
    frames += more
    stopped = next(e for e in more_events if e["type"] == "stopped")
    assert stopped["replaced"] == 0 and not any(f.cut for f in frames)
    assert [f.seq for f in frames] == list(range(len(frames)))
    assert frames[-1].rest and frames[-1].seq == stopped["rest_seq"] and not any(f.rest for f in frames[:-1])
    np.testing.assert_array_equal(frames[-1].dof_pos, frames[-2].dof_pos)
    assert more_events[-1]["type"] == "done" and more_events[-1]["reason"] == "stopped"
    assert more_events[-1]["next_seq"] == len(frames)
    assert again["type"] == "stopped" and again["rest_seq"] == stopped["rest_seq"] and again["replaced"] == 0
    q = np.stack([f.dof_pos for f in frames])
    assert float(np.abs(np.diff(q, axis=0)).max()) < JUMP_BOUND


def test_a_searched_instruction_streams_the_searchs_chosen_chunks(make_server):
    """With ``"search": 3`` the session streams whole chosen chunks, decoded once (in its own decoder,
    beside their rivals): the frames are those the one pipeline's search gives offline, the same seed."""
    from uniact_core.generator.pipeline import Pipeline
    from uniact_core.generator.sampling import Sampling
    from uniact_core.generator.search import Search

    server = make_server(lead=float("inf"))
    text = "wave the left hand"
    with connect(server.url, open_timeout=5) as ws:
        ws.send(json.dumps({"type": "instruct", "text": text, "seconds": 2, "min_seconds": 2, "search": 3, "seed": 4}))
        frames, events = collect(ws, timeout=60)
    assert [e["type"] for e in events] == ["started", "done"], events
    assert [f.seq for f in frames] == list(range(60))
    timing = events[1]["timing"]
    assert timing["tokens"] == 60 // server.target.downsample and timing["decode_ms_per_chunk"] > 0
    pipeline = Pipeline(server.generator, chunk=server.config.chunk)
    offline = pipeline.generate({"text": server.generator.condition_tokenizer("text").encode(text)}, seconds=2, min_seconds=2,
                                sampling=Sampling(temperature=server.config.temperature, seed=4), search=Search(3, {"text": text}))  # fmt: skip
    np.testing.assert_allclose(np.stack([f.dof_pos for f in frames]), offline.dof_pos, atol=1e-4)
