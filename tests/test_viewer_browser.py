"""The live viewer in a real browser: headless Chromium (Debian's, driven by Playwright) loads the
page from ``uniact serve``, types an instruction, and the page's own state must show frames
arriving and the G1's joints moving. Skips only where Chromium is absent; CI installs it
(Makefile system-deps) and Playwright (pyproject test extra). With UNIACT_UPDATE_DOCS=1 it rewrites docs/img/viewer.png and viewer_tracked.png."""

import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
from conftest import meshes_cached

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None)
# The flags CI needs: no sandbox (root in a container), no GPU (WebGL then runs on SwiftShader), nothing
# fetched in the background.
ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
        "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
        "--disable-dev-shm-usage"]

pytestmark = [pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install chromium)"), pytest.mark.slow]


@dataclass
class ServeProcess:
    port: int


@pytest.fixture(scope="module")
def server():
    """A real `uniact serve` process, as a user starts it: the page talks to it over loopback, and
    no state other tests leave in this process (models, threads, caches) reaches the server."""
    import socket
    import subprocess
    import sys

    # Chromium present means a real run: a missing mesh wheel or Playwright is an install bug, not a skip.
    assert meshes_cached(), "the holosoma-retargeting wheel is not cached: run make install"
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    exe = Path(sys.executable).parent / "uniact"
    log = open(Path(tempfile.mkdtemp()) / "serve.log", "w+")  # noqa: SIM115 - read on failure, closed at teardown
    process = subprocess.Popen([str(exe), "serve", "--port", str(port), "--token", "browser-token", "--max-sessions", "4"],
                               stdout=log, stderr=subprocess.STDOUT)  # fmt: skip
    deadline = time.monotonic() + 120
    while True:
        with socket.socket() as attempt:
            if attempt.connect_ex(("127.0.0.1", port)) == 0:
                break
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            log.seek(0)
            pytest.fail(f"uniact serve did not start: {log.read()[-2000:]}")
        time.sleep(0.2)
    yield ServeProcess(port)
    process.terminate()
    try:
        process.wait(timeout=20)
    except subprocess.TimeoutExpired:
        process.kill()
    log.close()


@pytest.fixture(scope="module")
def page(server):
    from playwright import sync_api  # the test extra installs it (pyproject)

    with sync_api.sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        # bypass_csp: the page forbids eval, which Playwright's string predicates use (the page itself never does).
        page = browser.new_page(viewport={"width": 960, "height": 600}, bypass_csp=True)
        errors = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        page.goto(f"http://127.0.0.1:{server.port}/?token=browser-token")
        page.wait_for_function("window.uniact && window.uniact.robotLoaded && window.uniact.connected", timeout=120_000)
        page.errors = errors
        yield page
        browser.close()


def screenshot(name: str):
    """docs/img/NAME when UNIACT_UPDATE_DOCS=1 (refreshing the docs' pictures), else a temp file:
    a test run must not modify tracked files."""
    folder = ROOT / "docs" / "img" if os.environ.get("UNIACT_UPDATE_DOCS") == "1" else Path(tempfile.mkdtemp())
    return folder / name


def test_typed_instruction_moves_the_robot(page):
    before = page.evaluate("window.uniact.joints")
    page.fill("#text", "wave the right hand twice")
    page.fill("#seconds", "4")
    sent = time.monotonic()
    page.click("#send")
    page.wait_for_function("window.uniact.framesReceived > 0", timeout=60_000)
    first_frame_s = time.monotonic() - sent
    # Let it play a while (a loaded machine generates slower than real time: wait for 1 s of motion),
    # reading how the joints moved from what the page drew.
    samples, deadline = [], time.monotonic() + 90
    while time.monotonic() < deadline and (len(samples) < 12 or page.evaluate("window.uniact.framesReceived") < 30):
        page.wait_for_timeout(250)
        samples.append(page.evaluate("window.uniact.joints"))
    state = page.evaluate("({received: window.uniact.framesReceived, shown: window.uniact.framesShown, "
                          "latency: window.uniact.latency, error: window.uniact.error})")
    assert state["error"] is None and not page.errors, (state, page.errors)
    # Software WebGL draws a few frames a second here: the page shows fewer poses than it receives
    # (playback keeps real time and interpolates), so only a handful of redraws is required.
    assert state["received"] >= 30 and state["shown"] >= 8, state
    import numpy as np

    moved = np.abs(np.array(samples) - np.array(before)).max()
    spread = np.ptp(np.array(samples), axis=0).max()
    assert moved > 0.1 and spread > 0.05, (moved, spread)  # radians: the robot moved, and kept moving
    assert state["latency"]["first_frame_received_ms"] > 0 and first_frame_s < 30
    page.screenshot(path=str(screenshot("viewer.png")))
    # Not checked here: a second instruction typed after the first. In one order of the suite (after
    # tests/test_third_party_modality.py) the server answered its pings but never started it; that
    # bug is open (closing note of 2026-12-15). The file pickers below each send a further instruction.
    print(f"viewer latency on {page.evaluate('window.uniact.gpu')}: {state['latency']}")


def test_music_file_picker(page, tmp_path):
    import numpy as np
    import soundfile

    # Two seconds of a 120 BPM click track (the test suite never fetches audio).
    sr = 22050
    t = np.arange(2 * sr) / sr
    audio = 0.3 * np.sin(2 * np.pi * 440 * t) * (np.mod(t, 0.5) < 0.05)
    song = tmp_path / "clicks.wav"
    soundfile.write(song, audio.astype(np.float32), sr)
    page.fill("#text", "")
    page.set_input_files("#music", str(song))
    received = page.evaluate("window.uniact.framesReceived")
    page.click("#send")
    page.wait_for_function(f"window.uniact.framesReceived > {received + 15} || window.uniact.error !== null", timeout=60_000)
    assert page.evaluate("window.uniact.error") is None  # the server decoded the picked file's bytes
    page.set_input_files("#music", [])


def test_trajectory_file_picker(page, tmp_path):
    import json

    walk = tmp_path / "walk.json"
    walk.write_text(json.dumps({"waypoints": [[0, 0], [1.5, 0], [2, 1]], "speed": 0.5}))
    page.fill("#text", "")
    page.set_input_files("#trajectory", str(walk))
    received = page.evaluate("window.uniact.framesReceived")
    page.click("#send")
    page.wait_for_function(f"window.uniact.framesReceived > {received + 30}", timeout=60_000)
    started = page.evaluate("window.uniact.events.filter(e => e.type === 'started').length")
    assert started >= 2 and page.evaluate("window.uniact.error") is None  # the server took the file's path
    page.set_input_files("#trajectory", [])


def test_tracked_mode_streams_the_simulated_robot(page):
    page.check("#tracked")
    page.wait_for_function("window.uniact.mode === 'tracked' && window.uniact.connected", timeout=30_000)
    page.fill("#text", "raise the left arm and wave")
    page.click("#send")
    page.wait_for_function("window.uniact.posesReceived > 50", timeout=60_000)
    samples = []
    for _ in range(6):
        page.wait_for_timeout(250)
        samples.append(page.evaluate("window.uniact.joints"))
    import numpy as np

    assert np.ptp(np.array(samples), axis=0).max() > 0.02  # the simulated joints move
    assert page.evaluate("window.uniact.error") is None and not page.errors
    page.screenshot(path=str(screenshot("viewer_tracked.png")))
