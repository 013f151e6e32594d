"""The live viewer's HTTP side on the WebSocket port (no browser: tests/test_viewer_browser.py).

One server with a token, on the shipped generator; requests go through urllib like a browser's."""

import struct
import urllib.error
import urllib.parse
import urllib.request

import numpy as np
import pytest
from conftest import meshes_cached

TOKEN = "s3cret viewer;token"  # characters a cookie value cannot hold as such


@pytest.fixture(scope="module")
def server():
    from uniact_core.streaming.config import ServerConfig
    from uniact_core.streaming.server import load_server

    instance = load_server(None, ServerConfig(port=0, token=TOKEN, max_sessions=4))
    instance.start_in_thread(timeout=60)
    yield instance
    instance.shutdown()


def get(server, path, headers=None):
    request = urllib.request.Request(f"http://127.0.0.1:{server.port}{path}", headers=headers or {})
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return response.status, dict(response.headers), response.read()
    except urllib.error.HTTPError as error:
        return error.code, dict(error.headers), error.read()


def test_token_rules(server):
    status, _, body = get(server, "/")
    assert status == 401 and b"token" in body
    assert get(server, "/static/viewer.js")[0] == 401
    assert get(server, "/?token=wrong")[0] == 401
    status, headers, body = get(server, "/?token=" + urllib.parse.quote(TOKEN))
    assert status == 200 and b"static/viewer.js" in body and headers["Content-Type"].startswith("text/html")
    cookie = headers["Set-Cookie"].split(";")[0]
    assert "HttpOnly" in headers["Set-Cookie"] and "default-src 'self'" in headers["Content-Security-Policy"]
    # The cookie the page got lets its own script and robot files load; so does a bearer header.
    status, _, script = get(server, "/static/viewer.js", {"Cookie": cookie})
    assert status == 200 and len(script) > 100_000
    assert get(server, "/robot/joints.json", {"Authorization": f"Bearer {TOKEN}"})[0] == 200


def test_routes_are_a_fixed_list(server):
    auth = {"Authorization": f"Bearer {TOKEN}"}
    for path in ("/static/../http.py", "/static/index.html", "/nothing", "/robot/meshes/..%2Fg1_29dof.urdf",
                 "/robot/meshes/pelvis.obj", "/robot/meshes/unknown_link.STL"):
        assert get(server, path, auth)[0] == 404, path


@pytest.mark.skipif(not meshes_cached(), reason="holosoma-retargeting wheel not cached (make install)")
def test_robot_files(server):
    import xml.etree.ElementTree as ET

    from uniact_core.robot import g1

    auth = {"Authorization": f"Bearer {TOKEN}"}
    status, _, urdf = get(server, "/robot/g1.urdf", auth)
    root = ET.fromstring(urdf)
    meshes = {m.get("filename") for m in root.iter("mesh")}
    assert status == 200 and "meshes/pelvis.STL" in meshes and not root.findall(".//collision")
    assert set(g1().joint_names) <= {j.get("name") for j in root.iter("joint")}
    for name in sorted(meshes)[:3]:  # every visual the page will ask for is served, as binary STL
        status, headers, stl = get(server, "/robot/" + name, auth)
        (count,) = struct.unpack_from("<I", stl, 80)
        assert status == 200 and headers["Content-Type"] == "model/stl" and len(stl) == 84 + 50 * count > 84


def test_pose_message_roundtrip():
    from uniact_core.viewer.tracked import FLAG_FELL, pack_pose, unpack_pose

    q = np.linspace(-1, 1, 29)
    flags, seq, t, root, quat, dof = unpack_pose(pack_pose(7, 1.5, [1, 2, 0.7], [1, 0, 0, 0], q, FLAG_FELL))
    assert (flags, seq, t) == (FLAG_FELL, 7, 1.5)
    assert np.allclose(root, [1, 2, 0.7]) and np.allclose(quat, [1, 0, 0, 0]) and np.allclose(dof, q, atol=1e-6)
