"""HTTP on the WebSocket port: the viewer page and the robot it draws.

``websockets`` calls :func:`process_request` with every incoming request before the opening
handshake. A WebSocket upgrade goes on to the motion protocol (``None``); any other GET is answered
here and the connection closes, which is all a page load of a few files needs.

Token rules are the WebSocket ones: a server started with ``--token`` answers only requests that
present it — ``?token=SECRET`` in the URL (the page keeps it and sends it in its ``auth`` message),
an ``Authorization: Bearer`` header, or the cookie the page's own response sets, so the script,
URDF and meshes it loads next need no token in their URLs.

Routes: ``/`` the page; ``/static/<file>`` its script, style and third-party licences;
``/robot/g1.urdf``, ``/robot/joints.json`` (joint order, default pose, sole links) and
``/robot/meshes/<link>.STL``.
"""

from __future__ import annotations

import asyncio
import hmac
import json
import logging
from functools import lru_cache
from http import HTTPStatus
from pathlib import Path
from urllib.parse import parse_qs, quote, unquote, urlsplit

log = logging.getLogger("uniact.viewer")

STATIC = Path(__file__).resolve().parent / "static"
STATIC_FILES = {
    "viewer.js": "text/javascript; charset=utf-8",
    "viewer.css": "text/css; charset=utf-8",
    "THIRD_PARTY_LICENSES.txt": "text/plain; charset=utf-8",
}
COOKIE = "uniact_token"
#: The page talks only to its own origin (WebSocket included); the script is one bundled file.
CSP = "default-src 'self'; connect-src 'self' ws: wss:; img-src 'self' data: blob:; style-src 'self'; object-src 'none'"
FOOT_LINKS = ("left_ankle_roll_link", "right_ankle_roll_link")


def _query_token(path: str) -> str | None:
    values = parse_qs(urlsplit(path).query).get("token")
    return values[0] if values else None


def _cookie_token(header: str | None) -> str | None:
    for part in (header or "").split(";"):
        name, _, value = part.strip().partition("=")
        if name == COOKIE:
            return unquote(value)
    return None


def authorized(token: str | None, path: str, headers) -> bool:
    """Whether a request presents ``token`` (always true when the server has none)."""
    if not token:
        return True
    scheme, _, bearer = (headers.get("Authorization") or "").partition(" ")
    offered = [_query_token(path), _cookie_token(headers.get("Cookie"))]
    if scheme.lower() == "bearer":
        offered.append(bearer.strip())
    return any(value is not None and hmac.compare_digest(value.encode(), token.encode()) for value in offered)


@lru_cache(maxsize=1)
def _joints_json() -> bytes:
    from uniact_core.robot import g1

    spec = g1()
    return json.dumps({"joint_names": list(spec.joint_names), "default_pos": [float(v) for v in spec.default_pos],
                       "foot_links": list(FOOT_LINKS), "fps": 30.0}).encode()  # fmt: skip


def _robot_file(name: str) -> tuple[bytes, str]:
    """``(body, content type)`` of a /robot/ file; KeyError when there is none."""
    from uniact_core.g1_meshes import mesh_stl, viewer_urdf

    if name == "g1.urdf":
        return viewer_urdf().encode(), "application/xml; charset=utf-8"
    if name == "joints.json":
        return _joints_json(), "application/json"
    if name.startswith("meshes/"):
        return mesh_stl(name[len("meshes/"):]), "model/stl"
    raise KeyError(name)


def _response(connection, status: HTTPStatus, body: bytes, content_type: str, extra: dict[str, str] | None = None):
    from websockets.datastructures import Headers
    from websockets.http11 import Response

    headers = Headers()
    headers["Content-Type"] = content_type
    headers["Content-Length"] = str(len(body))
    headers["Connection"] = "close"
    headers["X-Content-Type-Options"] = "nosniff"
    headers["Cache-Control"] = "no-cache"
    for key, value in (extra or {}).items():
        headers[key] = value
    return Response(status.value, status.phrase, headers, body)


def _text(connection, status: HTTPStatus, message: str):
    return _response(connection, status, (message + "\n").encode(), "text/plain; charset=utf-8")


async def process_request(token: str | None, connection, request):
    """``process_request`` of ``websockets.asyncio.server.serve`` (bind ``token`` with a lambda)."""
    if "websocket" in (request.headers.get("Upgrade") or "").lower():
        return None  # the motion protocol; its handler applies the token rules itself
    path = urlsplit(request.path).path
    if not authorized(token, request.path, request.headers):
        log.warning("%s: HTTP %s without the server token", connection.remote_address, path)
        return _text(connection, HTTPStatus.UNAUTHORIZED,
                     "this server needs its token: open http://HOST:PORT/?token=SECRET")  # fmt: skip
    if path in ("/", "/index.html"):
        extra = {"Content-Security-Policy": CSP}
        offered = _query_token(request.path)
        if token and offered is not None:
            # Quoted: a token may hold characters a cookie value cannot (";", spaces, ...).
            extra["Set-Cookie"] = f"{COOKIE}={quote(offered, safe='')}; HttpOnly; SameSite=Strict; Path=/"
        return _response(connection, HTTPStatus.OK, (STATIC / "index.html").read_bytes(), "text/html; charset=utf-8", extra)
    if path.startswith("/static/"):
        name = path[len("/static/"):]
        if name not in STATIC_FILES:  # a fixed list: no path ever reaches the file system unchecked
            return _text(connection, HTTPStatus.NOT_FOUND, f"no file {name!r}")
        return _response(connection, HTTPStatus.OK, (STATIC / name).read_bytes(), STATIC_FILES[name])
    if path.startswith("/robot/"):
        from uniact_core.holosoma_assets import AssetUnavailableError

        try:
            # Simplifying a mesh takes tens of ms the first time: off the event loop.
            body, content_type = await asyncio.to_thread(_robot_file, path[len("/robot/"):])
        except KeyError:
            return _text(connection, HTTPStatus.NOT_FOUND, f"no robot file {path!r}")
        except AssetUnavailableError as exc:
            return _text(connection, HTTPStatus.SERVICE_UNAVAILABLE, str(exc))  # says how to fetch them
        return _response(connection, HTTPStatus.OK, body, content_type, {"Cache-Control": "max-age=3600"})
    return _text(connection, HTTPStatus.NOT_FOUND, f"no page {path!r}")
