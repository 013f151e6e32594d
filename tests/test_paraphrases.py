"""The hand-written paraphrase set: its labels, its distance from the dataset templates, that no
training path reads it, and the kinematic side / body-part check that scores motions made from it."""

import re
from pathlib import Path

import numpy as np
import pytest

from uniact_core.errors import UniactInputError
from uniact_core.motion import MotionClip
from uniact_core.robot import g1

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def entries():
    from uniact_text.paraphrases import paraphrases

    return paraphrases()


def test_at_least_100_labelled_instructions_of_dataset_classes(entries, loaded_registry):
    from uniact_ua_net_mini.text_motions import VERBS

    assert len(entries) >= 100
    assert loaded_registry.modality("text").held_out_sets()["paraphrases"] == [dict(e) for e in entries]
    for e in entries:
        labels = e["labels"]
        assert labels["verb"] in VERBS, e
        # a side is named only where the class has one, or for both-handed / both-legged actions
        if labels["side"] in ("left", "right"):
            assert VERBS[labels["verb"]].sides, e
            assert labels["side"] in e["input"], e
    parts = {e["labels"]["part"] for e in entries}
    sides = {e["labels"]["side"] for e in entries}
    assert parts == {"arm", "leg", "torso"} and sides == {"left", "right", "both", "none"}
    assert len({e["labels"]["verb"] for e in entries}) >= 60


def test_no_instruction_is_a_template_text(entries):
    """Not one entry is a dataset phrase, and none contains a filled template phrase of 3+ words."""
    from uniact_ua_net_mini.text_motions import VERBS, _fill

    templates = set()
    for verb in VERBS.values():
        for phrase in verb.phrases:
            for side in ("left", "right", "both", None):
                for third in (False, True):
                    templates.add(_fill(phrase, side, third).lower())
    for e in entries:
        text = e["input"].lower()
        assert text not in templates, e
        long = [t for t in templates if len(t.split()) >= 3 and re.search(rf"\b{re.escape(t)}\b", text)]
        assert not long, (e, long)


def test_no_training_path_reads_the_set():
    """Only the text plugin (which ships it) and the evaluation (which scores it) name it."""
    readers = set()
    for path in [*ROOT.glob("uniact_core/**/*.py"), *ROOT.glob("plugins/**/*.py")]:
        source = path.read_text()
        if "held_out_sets" in source or "paraphrases.yaml" in source or "uniact_text.paraphrases" in source:
            readers.add(path.relative_to(ROOT).as_posix())
    allowed = {"uniact_core/tokenizer.py",  # declares the hook
               "plugins/modality_text/uniact_text/tokenizer.py", "plugins/modality_text/uniact_text/paraphrases.py"}  # fmt: skip
    assert "uniact_core/evaluation/generation.py" in readers
    assert all(r in allowed or r.startswith("uniact_core/evaluation/") for r in readers), readers
    pyproject = (ROOT / "plugins/modality_text/pyproject.toml").read_text()
    assert 'uniact_text = ["paraphrases.yaml"]' in pyproject  # shipped in the wheel


def test_a_malformed_set_is_refused_in_one_line():
    from uniact_text.paraphrases import parse

    with pytest.raises(UniactInputError, match="side must be one of"):
        parse({"instructions": [{"text": "wave", "verb": "wave", "side": "up", "part": "arm"}]})
    with pytest.raises(UniactInputError, match="listed twice"):
        parse({"instructions": [{"text": "wave", "verb": "wave", "side": "none", "part": "arm"}] * 2})
    with pytest.raises(UniactInputError, match="instructions"):
        parse(["wave"])


def _moving(joints: dict[str, float], seconds: float = 3.0) -> MotionClip:
    """The default stance with ``joints`` eased to an offset and back (rad)."""
    spec = g1()
    t = np.arange(round(seconds * 30)) / 30
    env = np.sin(np.pi * t / t[-1]) ** 2
    dof = np.tile(spec.default_pos, (len(t), 1))
    for name, offset in joints.items():
        dof[:, spec.index(name)] += env * offset
    return MotionClip(dof, 30.0)


def test_body_check_finds_the_limb_that_moves():
    from uniact_core.evaluation.held_out import body_check, limb_activity

    left_arm = limb_activity(_moving({"left_shoulder_pitch_joint": -1.5, "left_elbow_joint": -0.5}))
    assert body_check(left_arm, "left", "arm") == {"part": True, "side": True, "pass": True}
    assert body_check(left_arm, "right", "arm")["pass"] is False  # the other arm did not move
    assert body_check(left_arm, "none", "leg")["pass"] is False
    knee = {"right_hip_pitch_joint": -0.8, "right_knee_joint": 1.2}
    right_leg = limb_activity(_moving(knee))
    assert body_check(right_leg, "right", "leg")["pass"] and not body_check(right_leg, "left", "leg")["side"]
    both = limb_activity(_moving({"left_shoulder_roll_joint": 1.2, "right_shoulder_roll_joint": -1.2}))
    assert body_check(both, "both", "arm")["pass"] and not body_check(left_arm, "both", "arm")["pass"]
    # a waist lean to the left (negative roll) and a twist to the right (negative yaw)
    lean = limb_activity(_moving({"waist_roll_joint": -0.35}))
    twist = limb_activity(_moving({"waist_yaw_joint": -0.7}))
    assert body_check(lean, "left", "torso")["pass"] and not body_check(lean, "right", "torso")["pass"]
    assert body_check(twist, "right", "torso")["pass"] and not body_check(twist, "left", "torso")["pass"]
    # bending the waist moves the hands in the world, not the arms: the arm check does not pass
    bow = limb_activity(_moving({"waist_pitch_joint": 0.45}))
    assert body_check(bow, "none", "torso")["pass"] and not body_check(bow, "none", "arm")["part"]
    still = limb_activity(_moving({}))
    assert all(abs(v) < 1e-6 for v in still.values())  # float32 frames against the float64 stance
    assert not any(body_check(still, "none", part)["part"] for part in ("arm", "leg", "torso"))
