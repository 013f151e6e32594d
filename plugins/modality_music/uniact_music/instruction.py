"""How music travels in a streaming message: the audio file's bytes (``{"base64"}``), or
``{"path"}`` under the server's ``--allowed-root``; its length is checked before decoding
wherever the format allows."""

from __future__ import annotations

import base64
import contextlib
import io
from typing import Any

from uniact_core.errors import UniactInputError
from uniact_core.tokenizer import MessageContext


def from_message(tokenizer, spec: Any, context: MessageContext) -> tuple[Any, int]:
    import soundfile as sf

    from uniact_music.features import decode_error

    field = context.field
    max_seconds = getattr(context.limits, "max_audio_seconds", 120.0)
    if isinstance(spec, dict) and "path" in spec:
        path = context.resolve(spec["path"], field)
        # Check the length before decoding; a format libsndfile cannot read (e.g. mp3) is left to
        # the loader, which reports a broken file, and its length is checked after decoding.
        duration = None
        with contextlib.suppress(RuntimeError, sf.LibsndfileError):
            duration = sf.info(str(path)).duration
        if duration is not None and duration > max_seconds:
            raise UniactInputError(f"{field} lasts {duration:.0f} s; the limit is {max_seconds:.0f} s")
        audio, sr = tokenizer.load(path)
    else:
        data = spec.get("base64") if isinstance(spec, dict) else spec
        if not isinstance(data, str):
            raise UniactInputError(f'{field} must be {{"path": ...}} or {{"base64": "<audio file bytes>"}}')
        try:
            raw = base64.b64decode(data, validate=True)
        except (ValueError, TypeError) as exc:
            raise UniactInputError(f"{field}: invalid base64 ({exc})") from None
        try:
            info = sf.info(io.BytesIO(raw))
            if info.duration > max_seconds:
                raise UniactInputError(f"{field} lasts {info.duration:.0f} s; the limit is {max_seconds:.0f} s")
            audio, sr = sf.read(io.BytesIO(raw), dtype="float32", always_2d=True)
        except UniactInputError:
            raise
        except Exception as exc:  # noqa: BLE001 - libsndfile raises several types for garbage
            raise UniactInputError(f"{field}: cannot decode the audio bytes (WAV/FLAC/OGG expected): {decode_error(exc)}") from None
        audio = audio.mean(axis=1)
    if len(audio) / sr > max_seconds:
        raise UniactInputError(f"{field} lasts {len(audio) / sr:.0f} s; the limit is {max_seconds:.0f} s")
    return audio, sr
