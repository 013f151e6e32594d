"""Real recordings for the music tokenizer (``uniact data music``): freely licensed songs from three
Debian packages, decoded, cut into clips, split by song and written as a UniAct dataset.

Everything downloaded or unpacked lives under ``$UNIACT_CACHE/music/`` (never committed)::

    debs/<package>_<version>_all.deb     what ``apt-get download`` fetched
    <package>_<version>/usr/share/...    the package unpacked with ``dpkg-deb -x`` (no root needed)

The dataset's clips are ``modality: "music"`` records with audio and **no motion** (``motion:
null``): real music has no dance, so only the music tokenizer trains on it (``uniact train
tokenizer music --data DIR``); paired music → dance data stays UA-Net-mini's.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from uniact_core.atomic import atomic_dir, write_text_atomic
from uniact_core.dataset.format import FORMAT, ClipRecord
from uniact_core.errors import UniactInputError
from uniact_core.paths import cache_root
from uniact_music.features import FPS, SAMPLE_RATE, SILENCE_RMS

#: Clip length: the same order as UA-Net-mini's music clips (≈ 18 s), long enough for librosa's
#: tempo estimate to settle, short enough that a song gives ten or more clips.
CLIP_SECONDS = 20.0
#: A song's tail shorter than this joins the previous clip instead of becoming a clip of its own.
MIN_CLIP_SECONDS = 5.0
#: Leading/trailing audio this far below the song's peak (dB) is silence, not music.
TRIM_TOP_DB = 50.0
TEST_FRACTION = 0.25


@dataclass(frozen=True)
class Song:
    key: str  # "<package short name>/<slug>": the clip group, so a song lies on one side of the split
    title: str
    artist: str
    stems: tuple[str, ...]  # files inside the package, summed into one mix
    seconds: float  # measured length (shown by --list before anything is downloaded)


@dataclass(frozen=True)
class Package:
    name: str
    version: str  # pinned: the song table below describes exactly this version
    short: str
    licence: str
    redistributable: bool
    songs: tuple[Song, ...]


_FOF = "usr/share/games/fretsonfire/data/songs"
_SING = "usr/share/games/singularity/music"


def _fof(short: str, folder: str, title: str, artist: str, seconds: float) -> Song:
    slug = folder.lower().replace(" ", "_")
    # Frets on Fire ships stems: song.ogg is the band without the lead guitar, guitar.ogg the
    # guitar alone (uncorrelated, so one is not a mix containing the other); the song is their sum.
    return Song(f"{short}/{slug}", title, artist, (f"{_FOF}/{short}/{folder}/song.ogg", f"{_FOF}/{short}/{folder}/guitar.ogg"), seconds)


def _sing(member: str, seconds: float) -> Song:
    title = Path(member).stem
    return Song(f"singularity/{title.lower().replace(' ', '_')}", title, "Max McCracken", (f"{_SING}/{member}",), seconds)


_MULDJORD = "Muldjord - www.muldjord.com"
_SECTOID = "Sectoid (Carlos Viola Iborra)"

PACKAGES: tuple[Package, ...] = (
    Package("fretsonfire-songs-muldjord", "2.dfsg-2.1", "muldjord",
            "CC BY-SA 3.0 (El Senator / Muldjord, 2009)", True, (
                _fof("muldjord", "armygeddon", "Armygeddon", _MULDJORD, 197.6),
                _fof("muldjord", "chaos_god", "Chaos God", _MULDJORD, 183.5),
                _fof("muldjord", "internal_degeneration", "Internal Degeneration", _MULDJORD, 223.6),
                _fof("muldjord", "mutilated_mime", "Mutilated Mime", _MULDJORD, 193.7),
            )),
    Package("fretsonfire-songs-sectoid", "1.dfsg-3.1", "sectoid",
            "MIT-style permissive licence (Carlos Viola Iborra, 2006/2007)", True, (
                _fof("sectoid", "Escape from chaosland", "Escape from chaosland", _SECTOID, 206.2),
                _fof("sectoid", "Feelings", "Feelings", _SECTOID, 288.0),
                _fof("sectoid", "Metal madness", "Metal madness", _SECTOID, 143.7),
                _fof("sectoid", "War of freedom", "War of freedom", _SECTOID, 174.9),
            )),
    Package("singularity-music", "007-2", "singularity",
            "CC BY-SA 3.0 (Max McCracken, 2007-2012)", True, tuple(
                _sing(member, seconds) for member, seconds in (
                    ("A New Journey.ogg", 327.3), ("Aberrations.ogg", 309.6), ("Advanced Simulacra.ogg", 321.6),
                    ("Awakening.ogg", 208.0), ("By-Product.ogg", 291.6), ("Coherence.ogg", 228.6),
                    ("Deprecation.ogg", 276.9), ("Enemy Unknown.ogg", 260.0), ("Inevitable.ogg", 248.5),
                    ("Media Threat.ogg", 348.0), ("Nebula.ogg", 316.8), ("Orbital Elevator.ogg", 282.2),
                    ("Through Space.ogg", 233.7), ("lose/Chimes They Fade.ogg", 42.7),
                    ("lose/March Thee to Dis.ogg", 43.2), ("win/Apex Aleph.ogg", 104.5),
                )
            )),
)  # fmt: skip


def music_root() -> Path:
    return cache_root() / "music"


def package(name: str) -> Package:
    for entry in PACKAGES:
        if name in (entry.name, entry.short):
            return entry
    known = ", ".join(p.name for p in PACKAGES)
    raise UniactInputError(f"unknown music package {name!r}; known: {known}")


def unpacked(entry: Package) -> Path:
    return music_root() / f"{entry.name}_{entry.version}"


def _run(command: Sequence[str], what: str, cwd: Path | None = None) -> None:
    try:
        result = subprocess.run(list(command), check=False, capture_output=True, text=True, cwd=cwd, timeout=1800)
    except (OSError, subprocess.TimeoutExpired) as error:
        raise UniactInputError(f"{what} failed: {error}") from None
    if result.returncode != 0:
        lines = [line for line in (result.stderr or result.stdout).strip().splitlines() if not line.startswith("W:")]
        raise UniactInputError(f"{what} failed: {(lines or ['no output'])[-1]}")


def fetch(entry: Package, say: Callable[[str], None] = print) -> Path:
    """The package's files, unpacked under the cache; downloaded with ``apt-get download`` the first time."""
    root = unpacked(entry)
    if (root / ".complete").is_file():
        return root
    debs = music_root() / "debs"
    debs.mkdir(parents=True, exist_ok=True)
    deb = debs / f"{entry.name}_{entry.version}_all.deb"
    if not deb.is_file():
        if shutil.which("apt-get") is None:
            raise UniactInputError(f"apt-get is not available to download {entry.name}; put {deb.name} in {debs}")
        say(f"apt-get download {entry.name}={entry.version}")
        _run(["apt-get", "download", f"{entry.name}={entry.version}"], f"apt-get download {entry.name}={entry.version}", cwd=debs)
    if not deb.is_file():
        raise UniactInputError(f"apt-get download {entry.name}={entry.version} wrote no {deb.name} in {debs}")
    tmp = root.with_name(root.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    _run(["dpkg-deb", "-x", str(deb), str(tmp)], f"dpkg-deb -x {deb.name}")
    missing = [stem for song in entry.songs for stem in song.stems if not (tmp / stem).is_file()]
    if missing:
        shutil.rmtree(tmp, ignore_errors=True)
        raise UniactInputError(f"{deb.name} lacks {missing[0]} (and {len(missing) - 1} more): not the version this table describes")
    digest = hashlib.sha256(deb.read_bytes()).hexdigest()
    (tmp / ".complete").write_text(json.dumps({"deb": deb.name, "sha256": digest}))
    shutil.rmtree(root, ignore_errors=True)
    tmp.rename(root)
    return root


def decode_song(paths: Sequence[Path]) -> np.ndarray:
    """The stems of one song summed into a mono mix at the feature rate (15,360 Hz), float32.

    The mix is scaled down only when the sum would clip in a 16-bit file; otherwise the level is
    the recording's own, as ``uniact generate --music FILE`` would see it."""
    import librosa

    stems = []
    for path in paths:
        try:
            audio, _ = librosa.load(path, sr=SAMPLE_RATE, mono=True)
        except Exception as exc:  # noqa: BLE001 - soundfile and audioread raise many types for broken files
            raise UniactInputError(f"{path}: cannot decode audio ({type(exc).__name__}: {exc})") from None
        stems.append(audio)
    mix = np.zeros(max(len(s) for s in stems), dtype=np.float32)
    for audio in stems:
        mix[: len(audio)] += audio
    peak = float(np.abs(mix).max()) if len(mix) else 0.0
    if peak > 0.999:
        mix *= 0.999 / peak
    if not np.isfinite(mix).all():
        raise UniactInputError(f"{paths[0]}: decoded audio contains NaN or infinite samples")
    return mix


def cut_clips(audio: np.ndarray, sr: int = SAMPLE_RATE, clip_seconds: float = CLIP_SECONDS,
              min_seconds: float = MIN_CLIP_SECONDS) -> list[tuple[float, np.ndarray]]:  # fmt: skip
    """``[(start seconds, samples)]``: consecutive clips of ``clip_seconds`` after trimming the
    song's leading and trailing silence; a short tail joins the last clip, silent clips are dropped."""
    import librosa

    if clip_seconds < min_seconds:
        raise UniactInputError(f"clip length {clip_seconds} s is below the {min_seconds} s minimum")
    audio = np.asarray(audio, dtype=np.float32)
    if len(audio) < min_seconds * sr or float(np.abs(audio).max(initial=0.0)) == 0.0:
        return []
    _, (first, last) = librosa.effects.trim(audio, top_db=TRIM_TOP_DB, frame_length=2048, hop_length=512)
    size, short = round(clip_seconds * sr), round(min_seconds * sr)
    bounds = list(range(first, last, size))
    pieces = [[start, min(start + size, last)] for start in bounds]
    if len(pieces) > 1 and pieces[-1][1] - pieces[-1][0] < short:
        tail = pieces.pop()
        pieces[-1][1] = tail[1]
    clips = []
    for start, stop in pieces:
        piece = audio[start:stop]
        # A quiet passage is music; a clip at the silence threshold of the feature extractor is not.
        if stop - start >= short and float(np.sqrt(np.mean(piece**2))) >= 10 * SILENCE_RMS:
            clips.append((start / sr, piece))
    return clips


def song_splits(packages: Sequence[Package], seed: int, test_fraction: float = TEST_FRACTION) -> dict[str, str]:
    """Song key → ``train``/``test``, drawn within each package (seeded), so every package has
    held-out songs (at least one where it has two or more) and no song is on both sides."""
    splits = {}
    for index, entry in enumerate(packages):
        keys = sorted(song.key for song in entry.songs)
        order = np.random.default_rng(np.random.SeedSequence([seed, 0x3A5C, index])).permutation(len(keys))
        n_test = max(1, round(test_fraction * len(keys))) if len(keys) > 1 else 0
        test = {keys[i] for i in order[:n_test]}
        splits |= {k: ("test" if k in test else "train") for k in keys}
    return splits


def _beats(features: np.ndarray) -> list[float]:
    return [round(float(i) / FPS, 3) for i in np.flatnonzero(features[:, 34] > 0.5)]


def write_music_dataset(out: str | Path, packages: Sequence[Package], sources: dict[str, Path], seed: int = 0,
                        clip_seconds: float = CLIP_SECONDS, say: Callable[[str], None] = print,
                        info: dict | None = None) -> Path:  # fmt: skip
    """Decode every song of ``packages`` (stems under ``sources[package name]``), cut, compute
    the music features of every clip (warming the feature cache the tokenizer training reads)
    and write the dataset atomically. Returns ``out``."""
    import soundfile

    from uniact_music.tokenizer import FEATURE_VERSION, MusicTokenizer

    tokenizer = MusicTokenizer()
    splits = song_splits(packages, seed)
    records: list[ClipRecord] = []
    with atomic_dir(out) as tmp:
        (tmp / "audio").mkdir()
        for entry in packages:
            for song in entry.songs:
                audio = decode_song([sources[entry.name] / stem for stem in song.stems])
                clips = cut_clips(audio, SAMPLE_RATE, clip_seconds)
                for start, piece in clips:
                    clip_id = f"music-{len(records):05d}"
                    path = tmp / "audio" / f"{clip_id}.wav"
                    soundfile.write(path, piece, SAMPLE_RATE, subtype="PCM_16")
                    # Features of the written file (16-bit), the bytes training will hash and read.
                    features = tokenizer.features(path)
                    beats = _beats(features)
                    tempo = 60.0 / float(np.median(np.diff(beats))) if len(beats) > 2 else None
                    records.append(ClipRecord(
                        id=clip_id, modality="music", group=song.key, split=splits[song.key],  # type: ignore[arg-type]
                        motion=None, frames=len(features), duration=round(len(piece) / SAMPLE_RATE, 4),  # type: ignore[arg-type]
                        audio=f"audio/{clip_id}.wav",
                        labels={"source": entry.name, "song": song.title, "artist": song.artist,
                                "licence": entry.licence, "start": round(start, 3),
                                "tempo": round(tempo, 2) if tempo else None, "beats": beats,
                                "beats_from": "librosa (estimated)"},
                    ))  # fmt: skip
                say(f"{song.key:40s} {splits[song.key]:5s} {len(audio) / SAMPLE_RATE:6.1f} s → {len(clips)} clips")
        if not records:
            raise UniactInputError("no clips: every song was silent or shorter than a clip")
        index = {
            "format": FORMAT, "name": "real-music", "scale": "real", "seed": seed, "fps": FPS,
            "feature_version": FEATURE_VERSION, "clip_seconds": clip_seconds,
            "packages": [{"name": p.name, "version": p.version, "licence": p.licence,
                          "songs": {s.key: splits[s.key] for s in p.songs}} for p in packages],
            **(info or {}), "clips": [asdict(r) for r in records],
        }  # fmt: skip
        write_text_atomic(tmp / "index.json", json.dumps(index, indent=1, sort_keys=True))
    return Path(out)


def build(out: str | Path, names: Sequence[str] | None = None, seed: int = 0, clip_seconds: float = CLIP_SECONDS,
          say: Callable[[str], None] = print) -> Path:  # fmt: skip
    """``uniact data music``: fetch (cached), decode, cut, compute features, split by song, write."""
    chosen = [package(n) for n in names] if names else list(PACKAGES)
    sources = {entry.name: fetch(entry, say) for entry in chosen}
    digests = {entry.name: json.loads((sources[entry.name] / ".complete").read_text())["sha256"] for entry in chosen}
    return write_music_dataset(out, chosen, sources, seed, clip_seconds, say, info={"deb_sha256": digests})
