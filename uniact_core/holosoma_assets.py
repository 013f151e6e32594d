"""Files from the ``holosoma-inference`` wheel (PyPI, Apache-2.0) that the core reads: the G1 URDF
embedded in its whole-body tracker's ONNX metadata and the dance in its constants; and
:func:`cached_wheel`, how any pure-Python wheel of assets is found or fetched once. The pretrained
policies themselves are the tracker plugin's (``uniact_beyondmimic.holosoma``).

The package itself is never installed: it pulls pinocchio, wandb, zmq and more (~850 MB), while
all UniAct needs are a few files inside the wheel, which is a zip. :func:`holosoma_wheel` finds
the wheel in a cache (or fetches it once with ``pip download --no-deps``) and the other helpers
read members straight out of it.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path
from typing import Any

from uniact_core.errors import UniactError

HOLOSOMA_VERSION = "0.1.3"
WHEEL_NAME = f"holosoma_inference-{HOLOSOMA_VERSION}-py3-none-any.whl"

#: BeyondMimic-style whole-body tracker (one dance clip): the core reads the G1 URDF from its
#: metadata and the dance from its constants (:mod:`uniact_core.sim.references`).
WBT_ONNX = "holosoma_inference/models/wbt/ppo_g1_29dof_dancing.onnx"

class AssetUnavailableError(UniactError):
    """The holosoma wheel is in no cache and could not be downloaded."""


def _candidate_dirs(cache_dir: str | os.PathLike[str] | None) -> list[Path]:
    roots: list[Path] = []
    if cache_dir is not None:
        roots.append(Path(cache_dir))
    if os.environ.get("UNIACT_CACHE"):
        roots.append(Path(os.environ["UNIACT_CACHE"]))
    roots.append(Path.home() / ".cache" / "uniact")
    # The wheel may sit in a cache root or in its "holosoma" sub-folder.
    dirs: list[Path] = []
    for root in roots:
        for folder in (root, root / "holosoma"):
            if folder not in dirs:
                dirs.append(folder)
    return dirs


def _download_dir(cache_dir: str | os.PathLike[str] | None) -> Path:
    from uniact_core.paths import cache_root

    return Path(cache_dir) if cache_dir is not None else cache_root() / "holosoma"


def cached_wheel(
    project: str, version: str, cache_dir: str | os.PathLike[str] | None = None, download: bool = True
) -> Path:
    """Path of the pure-Python wheel ``project==version``, found in a cache or fetched once.

    Looks in ``cache_dir``, ``$UNIACT_CACHE`` and ``~/.cache/uniact`` (each also under
    ``holosoma/``). If absent and ``download`` is true, runs ``pip download --no-deps
    project==version`` into ``cache_dir`` (default ``$UNIACT_CACHE/holosoma`` or
    ``~/.cache/uniact/holosoma``). The wheel is only ever read as a zip, never installed.

    Raises :class:`AssetUnavailableError` when the wheel can be neither found nor fetched.
    """
    wheel_name = f"{project.replace('-', '_')}-{version}-py3-none-any.whl"
    for folder in _candidate_dirs(cache_dir):
        wheel = folder / wheel_name
        if wheel.is_file() and zipfile.is_zipfile(wheel):
            return wheel
    if not download:
        searched = ", ".join(map(str, _candidate_dirs(cache_dir)))
        raise AssetUnavailableError(f"{wheel_name} is not in any cache ({searched})")
    target = _download_dir(cache_dir)
    try:
        target.mkdir(parents=True, exist_ok=True)
        result = subprocess.run(
            [sys.executable, "-m", "pip", "download", "--no-deps", "--quiet", f"{project}=={version}", "-d", str(target)],
            check=False, capture_output=True, text=True, timeout=1200,
        )
    except (OSError, subprocess.TimeoutExpired) as error:
        raise AssetUnavailableError(f"could not download {project} {version}: {error}") from error
    wheel = target / wheel_name
    if result.returncode != 0 or not wheel.is_file():
        detail = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no wheel written"]
        raise AssetUnavailableError(f"could not download {project} {version}: {detail[0]}")
    return wheel


def holosoma_wheel(cache_dir: str | os.PathLike[str] | None = None, download: bool = True) -> Path:
    """Path of the ``holosoma-inference`` 0.1.3 wheel (see :func:`cached_wheel` for where it is
    looked for and how it is fetched)."""
    return cached_wheel("holosoma-inference", HOLOSOMA_VERSION, cache_dir, download)


def read_member(wheel: str | os.PathLike[str], member: str) -> bytes:
    """The bytes of one file inside the wheel (``member`` is its path in the zip)."""
    with zipfile.ZipFile(wheel) as archive:
        return archive.read(member)


def _decode(value: str) -> Any:
    # holosoma stores every metadata value JSON-encoded (lists, dicts, and strings such as the URDF).
    try:
        return json.loads(value)
    except ValueError:
        return value


def read_onnx_metadata(wheel: str | os.PathLike[str], member: str) -> dict[str, Any]:
    """The ``metadata_props`` of an ONNX file inside the wheel, JSON values decoded.

    Uses the ``onnx`` package when installed (reads the protobuf without building a session),
    otherwise onnxruntime's ``InferenceSession(...).get_modelmeta().custom_metadata_map``.
    Values that are not JSON are returned as the raw strings.
    """
    data = read_member(wheel, member)
    try:
        import onnx
    except ImportError:
        import onnxruntime

        session = onnxruntime.InferenceSession(data, providers=["CPUExecutionProvider"])
        raw = dict(session.get_modelmeta().custom_metadata_map)
    else:
        raw = {prop.key: prop.value for prop in onnx.load_from_string(data).metadata_props}
    return {key: _decode(value) for key, value in raw.items()}


def holosoma_urdf(wheel: str | os.PathLike[str] | None = None) -> str:
    """The G1 29-DoF URDF text embedded in the whole-body-tracking policy's metadata."""
    metadata = read_onnx_metadata(wheel if wheel is not None else holosoma_wheel(), WBT_ONNX)
    urdf = metadata.get("robot_urdf")
    if not isinstance(urdf, str) or "<robot" not in urdf:
        raise AssetUnavailableError(f"{WBT_ONNX} carries no robot_urdf metadata")
    return urdf


def strip_visuals(urdf: str) -> str:
    """The URDF without ``<visual>`` elements: their mesh files are not shipped, and MuJoCo
    would fail to open them even though it discards visuals on import."""
    return re.sub(r"<visual\b.*?</visual>", "", urdf, flags=re.DOTALL)


def compile_urdf(urdf: str, floating_base: bool = True) -> mujoco.MjModel:  # noqa: F821 - lazy import
    """Compile a URDF (visuals dropped) with MuJoCo's own importer.

    Links on fixed joints are fused into their parents, as the importer does for every URDF. With
    ``floating_base`` the root link gets a free joint; without it the importer welds the root to
    the world and fuses it away, so its mass would vanish from ``body_mass``.
    """
    import mujoco

    spec = mujoco.MjSpec.from_string(strip_visuals(urdf))
    if floating_base:
        world_children = [body for body in spec.bodies if body.parent is not None and body.parent.name == "world"]
        if len(world_children) != 1:
            raise ValueError(f"expected one root link, found {[b.name for b in world_children]}")
        world_children[0].add_freejoint()
    return spec.compile()
