"""Write files so that a crash or a full disk never leaves a half-written one behind."""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import tempfile
import zipfile
from collections.abc import Iterator, Mapping
from pathlib import Path

import numpy as np

from uniact_core.errors import UniactInputError


def _read_only(path: Path) -> bool:
    """No write bit at all. Mode bits, not ``os.access``: as root ``os.access`` says yes to
    everything, and a file someone made read-only should not be replaced by any user."""
    return not (path.stat().st_mode & 0o222)


def check_output(target: str | os.PathLike, suffixes: tuple[str, ...] | None = None) -> Path:
    """Refuse, before any work, an output path that cannot or should not be written: a wrong
    suffix, an existing directory, a read-only file or folder, a parent that is a file or missing
    on a read-only place (``/proc``)."""
    target = Path(target)
    if suffixes is not None and target.suffix.lower() not in suffixes:
        raise UniactInputError(f"{target}: the output must end in {', '.join(suffixes)}")
    if target.is_dir():
        raise UniactInputError(f"{target} is a directory; give a file name")
    if target.exists() and _read_only(target):
        raise UniactInputError(f"{target} is read-only; not replacing it (chmod u+w it or choose another --out)")
    parent = target.parent
    while not parent.exists():  # the folders atomic_path would create: the first existing one decides
        parent = parent.parent
    if not parent.is_dir():
        raise UniactInputError(f"cannot write {target}: {parent} is not a directory")
    if _read_only(parent) or not os.access(parent, os.W_OK | os.X_OK):
        raise UniactInputError(f"cannot write {target}: {parent} is read-only")
    return target


@contextlib.contextmanager
def atomic_path(target: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; move it over ``target`` only if the block succeeds."""
    target = check_output(target)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp" + target.suffix, dir=target.parent)
    except OSError as exc:  # e.g. /proc, a read-only file system, a full disk
        raise UniactInputError(f"cannot write {target}: {exc.strerror or exc}") from None
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        try:
            with open(tmp_path, "rb+") as handle:
                os.fsync(handle.fileno())
            os.chmod(tmp_path, 0o644)  # mkstemp makes 0600 files; results are meant to be shared
            os.replace(tmp_path, target)
        except OSError as exc:
            raise UniactInputError(f"cannot write {target}: {exc.strerror or exc}") from None
    finally:
        tmp_path.unlink(missing_ok=True)


@contextlib.contextmanager
def atomic_dir(target: str | os.PathLike) -> Iterator[Path]:
    """Yield an empty directory beside ``target``; if the block succeeds it replaces ``target``
    whole (the old one stays intact until the new one is complete), else it is removed."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        yield tmp
        os.chmod(tmp, 0o755)
        if target.exists():
            old = target.with_name(f".{target.name}.old")
            shutil.rmtree(old, ignore_errors=True)
            os.replace(target, old)
            os.replace(tmp, target)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, target)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def write_text_atomic(target: str | os.PathLike, text: str) -> None:
    with atomic_path(target) as tmp:
        tmp.write_text(text)


def save_npz(target: str | os.PathLike, arrays: Mapping[str, np.ndarray]) -> None:
    """``np.savez`` that is atomic and byte-identical for identical arrays.

    ``np.savez`` stamps every member with the current time; datasets must be reproducible
    byte for byte, so members get a fixed timestamp and a fixed order.
    """
    with atomic_path(target) as tmp, zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_STORED) as archive:
        for name in arrays:
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.asanyarray(arrays[name]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            archive.writestr(info, buffer.getvalue())
