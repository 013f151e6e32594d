"""UA-Net-mini as a whole: deterministic, atomic, split by base motion, summarised by `data show`."""

import hashlib
import json

import pytest
from conftest import run_cli
from uniact_ua_net_mini.synth import synthesize

from uniact_core.dataset import Dataset
from uniact_core.errors import UniactInputError


def digest(root):
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    out = tmp_path_factory.mktemp("synth") / "a"
    synthesize(out, "tiny", seed=7, log=lambda *_: None)
    return out


def test_same_seed_gives_byte_identical_files(tiny, tmp_path):
    again = synthesize(tmp_path / "b", "tiny", seed=7, log=lambda *_: None)
    assert digest(tiny) == digest(again)
    other = synthesize(tmp_path / "c", "tiny", seed=8, log=lambda *_: None)
    assert digest(other) != digest(tiny)


def test_index_and_splits(tiny):
    dataset = Dataset(tiny)
    assert {c.modality for c in dataset} == {"text", "music", "trajectory"}
    by_group = {}
    for clip in dataset:
        by_group.setdefault((clip.modality, clip.group), set()).add(clip.split)
        assert (tiny / clip.motion).is_file()
        if clip.modality == "music":
            assert clip.audio and (tiny / clip.audio).is_file()
        if clip.modality == "text":
            assert len(set(clip.texts)) >= 3
    assert all(len(splits) == 1 for splits in by_group.values()), "a base motion straddles the split"
    test_share = sum(c.split == "test" for c in dataset) / len(dataset)
    assert 0.1 < test_share < 0.3
    motion = dataset.motion(dataset.select("trajectory")[0])
    assert motion.root_pos is not None and motion.fps == 30.0


def test_rebuild_replaces_atomically_and_leaves_no_temporaries(tmp_path):
    out = tmp_path / "d"
    synthesize(out, "tiny", seed=1, log=lambda *_: None)
    synthesize(out, "tiny", seed=2, log=lambda *_: None)
    assert json.loads((out / "index.json").read_text())["seed"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d"]


def test_bad_scale_and_missing_dataset(tmp_path):
    with pytest.raises(UniactInputError, match="unknown scale"):
        synthesize(tmp_path / "x", "huge")
    with pytest.raises(UniactInputError, match="not a UniAct dataset"):
        Dataset(tmp_path)


def test_data_show(tiny):
    result = run_cli("data", "show", str(tiny), "--json")
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)["modalities"]
    assert summary["text"]["verbs"] >= 30
    assert len(summary["music"]["genres"]) == 5
    assert summary["trajectory"]["hours"] > 0


def test_only_one_part_makes_the_same_clips_as_the_whole(tiny, tmp_path):
    walks = Dataset(synthesize(tmp_path / "walks", "tiny", seed=7, log=lambda *_: None, only=["trajectory"]))
    whole = Dataset(tiny)
    assert {c.modality for c in walks} == {"trajectory"} and walks.info["only"] == ["trajectory"]
    same = {c.id: (tiny / c.motion).read_bytes() for c in whole.select("trajectory")}
    assert {c.id: (walks.root / c.motion).read_bytes() for c in walks} == same
    with pytest.raises(UniactInputError, match="--only takes"):
        synthesize(tmp_path / "x", "tiny", only=["dance"])
