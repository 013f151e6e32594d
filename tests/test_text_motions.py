"""Procedural text→motion clips (UA-Net-mini): coverage, text, determinism and physical plausibility."""

from __future__ import annotations

import re

import mujoco
import numpy as np
import pytest
from uniact_ua_net_mini.text_motions import FPS, VERBS, _safe_build, generate_text_samples

from uniact_core.kinematics import G1Kinematics
from uniact_core.robot import g1

SEED = 1234


@pytest.fixture(scope="module")
def samples():
    return generate_text_samples(np.random.default_rng(SEED), 400)


def test_verb_coverage(samples):
    assert len(VERBS) >= 80
    seen = {v for s in samples for v in s.verbs}
    assert len(seen) >= 80
    assert all(s.modality == "text" for s in samples)


def test_descriptions(samples):
    for s in samples:
        assert len(set(s.texts)) >= 3, s.texts
        assert all(t.strip() for t in s.texts)
        assert "verb_params" in s.labels
        if not s.labels["composite"]:
            p = s.labels["verb_params"]
            side = p.get("side")
            joined = " ".join(s.texts)
            # side words only ever name the chosen side
            if side == "left":
                assert not re.search(r"\bright\b", joined), s.texts
            if side == "right":
                assert not re.search(r"\bleft\b", joined), s.texts
            if side is not None:
                assert all(side in t for t in s.texts), s.texts
            if VERBS[p["verb"]].counted and p["reps"] == 2:
                assert any(w in joined for w in ("twice", "two times")), s.texts
            if p["speed"] == "fast":
                assert any(w in joined for w in ("quick", "fast", "rapid")), s.texts
            if p["speed"] == "slow":
                assert "slow" in joined, s.texts


def test_groups_share_parameters(samples):
    by_group: dict[str, list] = {}
    for s in samples:
        by_group.setdefault(s.group, []).append(s)
    for members in by_group.values():
        ref = members[0]
        for m in members[1:]:
            assert m.labels["verb_params"] == ref.labels["verb_params"]
            np.testing.assert_array_equal(m.motion.dof_pos, ref.motion.dof_pos)


def test_composites(samples):
    comps = [s for s in samples if s.labels["composite"]]
    assert 0.08 * len(samples) <= len(comps) <= 0.25 * len(samples)
    for s in comps:
        assert len(s.verbs) == 2
        assert all(" then " in t for t in s.texts), s.texts


def test_deterministic():
    a = generate_text_samples(np.random.default_rng(7), 60)
    b = generate_text_samples(np.random.default_rng(7), 60)
    for x, y in zip(a, b):
        assert x.texts == y.texts and x.group == y.group and x.verbs == y.verbs
        np.testing.assert_array_equal(x.motion.dof_pos, y.motion.dof_pos)


def test_start_end_limits_velocity(samples):
    spec = g1()
    vmax = 0.0
    for s in samples:
        q = s.motion.dof_pos.astype(np.float64)
        assert s.motion.fps == FPS
        assert 3.0 - 1e-6 <= s.motion.duration <= 10.0 + 1e-6, (s.group, s.motion.duration)
        assert np.abs(q[0] - spec.default_pos).max() < 0.05
        assert np.abs(q[-1] - spec.default_pos).max() < 0.05
        assert (q >= spec.lower - 1e-5).all() and (q <= spec.upper + 1e-5).all()
        vmax = max(vmax, float(np.abs(np.diff(q, axis=0)).max() * FPS))
    assert vmax <= 10.0
    print(f"max joint speed {vmax:.2f} rad/s")


# ---------------------------------------------------------------------------------------------
# FK plausibility


class _Physics:
    """Grounded FK (G1Kinematics.ground_root) plus MuJoCo CoM and sole points."""

    def __init__(self) -> None:
        self.kin = G1Kinematics(["left_foot", "right_foot"])
        self.all = G1Kinematics()
        self.model = self.kin.model
        self.data = mujoco.MjData(self.model)
        feet = [self.model.body(n).id for n in ("left_ankle_roll_link", "right_ankle_roll_link")]
        self.sole = [np.flatnonzero(self.model.geom_bodyid == b) for b in feet]

    def run(self, q: np.ndarray) -> dict:
        root_pos, root_quat = self.kin.ground_root(q)
        feet, _ = self.kin.forward(q, root_pos, root_quat)
        bodies, _ = self.all.forward(q, root_pos, root_quat)
        contacts = self.kin.foot_contacts(q)
        com = np.empty((len(q), 3))
        soles = []
        m, d = self.model, self.data
        for i in range(len(q)):
            d.qpos[:3], d.qpos[3:7], d.qpos[7:] = root_pos[i], root_quat[i], q[i]
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            com[i] = d.subtree_com[0]
            pts = []
            for ids in self.sole:
                for g in ids:
                    axis = d.geom_xmat[g].reshape(3, 3)[:, 2]
                    half = m.geom_size[g, 1]
                    for end in (-1, 1):
                        p = d.geom_xpos[g] + end * half * axis
                        pts.append([p[0], p[1], p[2] - m.geom_size[g, 0]])
            soles.append(np.array(pts))
        return {"feet": feet, "bodies": bodies, "contacts": contacts, "com": com, "soles": np.array(soles)}


def _phases(mask: np.ndarray) -> list[tuple[int, int]]:
    out, start = [], None
    for i, c in enumerate(mask):
        if c and start is None:
            start = i
        if not c and start is not None:
            out.append((start, i))
            start = None
    if start is not None:
        out.append((start, len(mask)))
    return out


REPRESENTATIVE = [
    ("squat", None), ("deep squat", None), ("half squat", None), ("lunge", "left"), ("lunge", "right"),
    ("kick", "left"), ("kick", "right"), ("march", None), ("jog in place", None), ("high knees", None),
    ("step side to side", None), ("side leg raise", "right"), ("stomp", "left"), ("knee raise", "right"),
    ("stand on one leg", "left"), ("bow", None), ("lean", "left"), ("twist torso", "right"), ("crouch", None),
    ("wave", "both"), ("clap", None), ("golf swing", "left"), ("row", None), ("ski", None),
    ("shoot a basketball", None), ("pick up", None), ("dance", None), ("box", None), ("bounce", None),
    ("touch toes", None), ("jumping jacks", None),
]


@pytest.fixture(scope="module")
def physics():
    return _Physics()


def _clip(name, side, speed="fast", amp="big"):
    verb = VERBS[name]
    params = {"verb": name, "speed": speed if verb.speed else "normal", "reps": verb.reps[0] + (1 if verb.reps[1] > verb.reps[0] else 0),
              "amplitude": amp if verb.amp else "normal"}
    if verb.sides:
        params["side"] = side or "left"
    return _safe_build(verb, params)


def test_fk_plausibility(physics):
    max_slide = max_pen = 0.0
    for name, side in REPRESENTATIVE:
        q = _clip(name, side)
        r = physics.run(q)
        # no body (origin or foot site) more than 1 cm under the floor
        pen = max(0.0, -float(r["bodies"][..., 2].min()), -float(r["feet"][..., 2].min()))
        max_pen = max(max_pen, pen)
        # stance foot: no horizontal slide within a contact phase (pelvis xy is fixed at 0)
        for foot in range(2):
            for a, b in _phases(r["contacts"][:, foot]):
                xy = r["feet"][a:b, foot, :2]
                slide = float(np.linalg.norm(xy - xy[0], axis=1).max())
                max_slide = max(max_slide, slide)
                assert slide < 0.01, (name, side, foot, slide)
        assert pen < 0.01, (name, side, pen)
    print(f"max stance-foot slide {max_slide * 1000:.2f} mm, max penetration {max_pen * 1000:.2f} mm")


def test_static_poses_balanced(physics):
    static = [n for n, v in VERBS.items() if v.static]
    assert len(static) >= 8
    worst = np.inf
    for name in static:
        for side in (["left", "right"] if VERBS[name].sides else [None]):
            q = _clip(name, side, speed="normal", amp="big")
            r = physics.run(q)
            still = np.abs(np.gradient(q, axis=0)).max(axis=1) * FPS < 1e-3  # held frames
            mid = np.zeros(len(q), bool)
            mid[int(0.1 * len(q)) : int(0.9 * len(q))] = True
            idx = np.flatnonzero(still & mid)
            assert len(idx) > 0, name
            for i in idx:
                pts = r["soles"][i]
                pts = pts[pts[:, 2] < 0.015]
                lo, hi = pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
                c = r["com"][i, :2]
                margin = float(np.min(np.concatenate([c - lo, hi - c])))
                worst = min(worst, margin)
                assert margin > 0.0, (name, side, c, lo, hi)
    print(f"min CoM margin inside the feet's bounding box {worst * 1000:.1f} mm")


def test_generation_speed():
    import time

    start = time.perf_counter()
    generate_text_samples(np.random.default_rng(3), 300)
    rate = 300 / (time.perf_counter() - start)
    print(f"{rate:.0f} clips/s")
    assert rate > 1500 / 40
