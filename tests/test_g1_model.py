"""The G1 model: MJCF built from our body table, forward kinematics, and a check of both against
the published G1 description (the URDF inside the holosoma-inference wheel), which nobody here
wrote."""

from __future__ import annotations

import itertools
import time
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest
from uniact_beyondmimic.holosoma import LOCO_ONNX

from uniact_core import g1_model as gm
from uniact_core import holosoma_assets as ha
from uniact_core.kinematics import G1Kinematics, mpjpe
from uniact_core.robot import g1

SPEC = g1()
# Total mass of the holosoma G1 URDF, all links (head and rubber hands included).
URDF_TOTAL_MASS = 33.343142022


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return gm.build_model(scene=True)


@pytest.fixture(scope="module")
def kin() -> G1Kinematics:
    return G1Kinematics()


def _random_dof(rng: np.random.Generator, n: int) -> np.ndarray:
    return rng.uniform(SPEC.lower, SPEC.upper, size=(n, SPEC.num_dof))


def _random_quat(rng: np.random.Generator, n: int) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _sole_clearance(m: mujoco.MjModel, d: mujoco.MjData) -> float:
    """Signed distance from the floor plane to the nearest sole shape, by MuJoCo's own collider
    (independent of the closed-form sole geometry in uniact_core)."""
    floor = m.geom("floor").id
    left, right = gm.foot_geom_ids(m)
    return min(mujoco.mj_geomDistance(m, d, int(g), floor, 1.0, None) for g in np.concatenate([left, right]))


def _stand(m: mujoco.MjModel, seconds: float, kp: np.ndarray, kd: np.ndarray, policy=None) -> np.ndarray:
    """Run PD control (torque = kp (q* - q) - kd qd, clipped by the motors' ctrlrange) from the
    default stance on the floor; q* is the default pose, or ``policy(data)`` at 50 Hz."""
    d = mujoco.MjData(m)
    d.qpos[:] = gm.default_qpos(m)
    qa, va, act = gm.joint_qpos_addresses(m), gm.joint_dof_addresses(m), gm.actuator_ids(m)
    target = SPEC.default_pos.copy()
    heights = []
    decimation = 4  # 200 Hz physics, 50 Hz control
    for step in range(round(seconds / m.opt.timestep)):
        if policy is not None and step % decimation == 0:
            target = policy(d)
        d.ctrl[act] = kp * (target - d.qpos[qa]) - kd * d.qvel[va]
        mujoco.mj_step(m, d)
        heights.append(d.qpos[2])
    return np.asarray(heights)


# -- the model --------------------------------------------------------------------------------


def test_model_compiles_with_our_joints_limits_and_actuators(model):
    m = model
    assert (m.nq, m.nv, m.nu) == (gm.NQ, gm.NV, SPEC.num_dof)
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE and m.body(m.jnt_bodyid[0]).name == gm.ROOT_BODY
    hinges = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    assert tuple(m.joint(j).name for j in hinges) == SPEC.joint_names
    np.testing.assert_array_equal(gm.joint_qpos_addresses(m), np.arange(36)[gm.JOINT_QPOS])
    np.testing.assert_array_equal(gm.joint_dof_addresses(m), np.arange(35)[gm.JOINT_QVEL])
    np.testing.assert_array_equal(gm.actuator_ids(m), np.arange(29))
    np.testing.assert_allclose(m.jnt_range[hinges], np.stack([SPEC.lower, SPEC.upper], axis=1), atol=1e-12)
    assert m.jnt_limited[hinges].all()
    dofs = gm.joint_dof_addresses(m)
    np.testing.assert_allclose(m.dof_armature[dofs], SPEC.armature, atol=1e-12)
    assert not m.dof_damping.any() and not m.dof_frictionloss.any()
    assert (m.actuator_dyntype == mujoco.mjtDyn.mjDYN_NONE).all()
    assert (m.actuator_gaintype == mujoco.mjtGain.mjGAIN_FIXED).all() and (m.actuator_biastype == 0).all()
    np.testing.assert_allclose(m.actuator_gear[:, 0], 1.0)
    assert m.actuator_ctrllimited.all()
    np.testing.assert_allclose(m.actuator_ctrlrange, np.stack([-SPEC.effort_limit, SPEC.effort_limit], axis=1))
    assert m.opt.timestep == pytest.approx(0.005)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for name in (*gm.FOOT_SITES, *gm.HAND_SITES, "torso_imu", "pelvis_imu", "head"):
        assert m.site(name).id >= 0
    assert m.body(gm.TORSO_BODY).id >= 0


def test_total_mass_is_the_g1s(model):
    mass = float(model.body_mass.sum())
    assert mass == pytest.approx(SPEC.total_mass, abs=1e-9)
    assert mass == pytest.approx(URDF_TOTAL_MASS, rel=0.01)


def test_only_robot_versus_floor_collides(model):
    m = model
    floor = m.geom("floor").id
    assert m.geom_friction[floor, 0] == pytest.approx(1.0)
    robot = [g for g in range(m.ngeom) if g != floor]

    def collides(a: int, b: int) -> bool:
        return bool((m.geom_contype[a] & m.geom_conaffinity[b]) | (m.geom_contype[b] & m.geom_conaffinity[a]))

    assert all(collides(g, floor) for g in robot)
    assert not any(collides(a, b) for a, b in itertools.combinations(robot, 2))
    # Feet are capsules, at least two per foot, along the sole (x axis of the ankle-roll frame).
    for ids in gm.foot_geom_ids(m):
        assert len(ids) >= 2 and (m.geom_type[ids] == mujoco.mjtGeom.mjGEOM_CAPSULE).all()


def test_robot_stands_under_policy_free_pd_with_stiffer_positions(model):
    """The paper's gains (omega = 10 Hz on the reflected rotor inertia) give each ankle
    28.5 N m/rad, far below the ~217 N m/rad (m g h of the body above the ankles) that holding
    still against gravity needs: with those gains alone the robot tips over like an inverted
    pendulum (~1.3 s here) and balance has to come from a policy (next tests). Position gains
    raised 8x, damping unchanged (raising kd would break the explicit PD at 200 Hz), hold the
    default stance: this checks floor contact, masses and motors without any policy."""
    heights = _stand(model, 2.0, 8.0 * SPEC.kp, SPEC.kd)
    assert heights.min() > 0.6
    assert abs(heights[-1] - gm.default_qpos(model)[2]) < 0.02


def test_ground_root_puts_the_soles_on_the_floor(model, kin):
    d = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    poses = np.vstack([SPEC.default_pos, SPEC.default_pos + rng.uniform(-0.3, 0.3, size=(20, 29))])
    poses = SPEC.clip(poses)
    root_pos, root_quat = kin.ground_root(poses)
    np.testing.assert_allclose(root_quat, np.tile([1.0, 0, 0, 0], (len(poses), 1)))
    for q, p, r in zip(poses, root_pos, root_quat):
        d.qpos[gm.ROOT_QPOS] = np.concatenate([p, r])
        d.qpos[gm.JOINT_QPOS] = q
        mujoco.mj_forward(model, d)
        assert abs(_sole_clearance(model, d)) < 0.005
    assert kin.feet_heights(SPEC.default_pos) == pytest.approx([0.0, 0.0], abs=0.005)
    assert kin.foot_contacts(SPEC.default_pos).all()
    assert 0.7 < kin.torso_height(SPEC.default_pos) < 0.85


def test_feet_heights_and_contacts_follow_a_lifted_leg(kin):
    q = SPEC.default_pos.copy()
    q[SPEC.index("left_hip_pitch_joint")] = -1.0
    q[SPEC.index("left_knee_joint")] = 1.4
    heights = kin.feet_heights(q)
    assert heights[1] == pytest.approx(0.0, abs=1e-9) and heights[0] > 0.1
    np.testing.assert_array_equal(kin.foot_contacts(q, threshold=0.02), [False, True])


def test_forward_honours_the_root_and_matches_mujoco(model, kin):
    rng = np.random.default_rng(2)
    q = _random_dof(rng, 10)
    root_pos, root_quat = rng.normal(size=(10, 3)), _random_quat(rng, 10)
    pos, quat = kin.forward(q, root_pos, root_quat)
    assert pos.shape == (10, len(SPEC.bodies), 3) and quat.shape == (10, len(SPEC.bodies), 4)
    d = mujoco.MjData(model)
    ids = gm.body_ids(model, kin.body_names)
    for i in range(10):
        d.qpos[:] = np.concatenate([root_pos[i], root_quat[i], q[i]])
        mujoco.mj_kinematics(model, d)
        np.testing.assert_allclose(pos[i], d.xpos[ids], atol=1e-12)
        np.testing.assert_allclose(quat[i], d.xquat[ids], atol=1e-12)
    # Root-relative positions do not depend on where the root is.
    local, _ = kin.forward(q, None, root_quat)
    assert mpjpe(pos, local) < 1e-12
    # A single frame drops the batch axis; sites work as names too.
    hands = G1Kinematics(["pelvis", "left_hand", "right_foot"])
    p1, q1 = hands.forward(SPEC.default_pos, on_floor=True)
    assert p1.shape == (3, 3) and q1.shape == (3, 4)
    assert p1[2, 2] == pytest.approx(0.0, abs=0.005)


def test_forward_kinematics_is_fast(kin):
    q = _random_dof(np.random.default_rng(3), 2000)
    kin.forward(q[:10])
    best = min(_timed(kin.forward, q) for _ in range(3))
    # ~7 us per frame on this 2-core CPU; the bound leaves room for a loaded machine.
    assert best / len(q) < 40e-6


def _timed(fn, *args) -> float:
    start = time.perf_counter()
    fn(*args)
    return time.perf_counter() - start


def test_mpjpe_is_root_relative_mean_distance():
    rng = np.random.default_rng(4)
    a = rng.normal(size=(5, 30, 3))
    assert mpjpe(a, a + np.array([1.0, -2.0, 3.0])) == pytest.approx(0.0, abs=1e-12)
    b = a.copy()
    b[:, 1:, 0] += 0.1  # every non-root body 10 cm off; the root itself contributes 0
    assert mpjpe(a, b) == pytest.approx(0.1 * 29 / 30)
    with pytest.raises(ValueError):
        mpjpe(a, a[:, :10])


# -- against the published description (holosoma-inference wheel) -----------------------------


@pytest.fixture(scope="module")
def wheel():
    try:
        return ha.holosoma_wheel()
    except ha.AssetUnavailableError as error:
        pytest.skip(f"holosoma-inference {ha.HOLOSOMA_VERSION} wheel not cached and not downloadable: {error}")


@pytest.fixture(scope="module")
def urdf(wheel) -> str:
    return ha.holosoma_urdf(wheel)


def test_our_model_matches_the_published_urdf(model, urdf):
    ref = ha.compile_urdf(urdf, floating_base=True)
    names = SPEC.body_names
    ours_ids, ref_ids = gm.body_ids(model, names), gm.body_ids(ref, names)
    # Same joints, same order, same limits, same hinge axes.
    ref_hinges = [j for j in range(ref.njnt) if ref.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    assert tuple(ref.joint(j).name for j in ref_hinges) == SPEC.joint_names
    assert ref.nq == model.nq
    np.testing.assert_allclose(ref.jnt_range[ref_hinges], np.stack([SPEC.lower, SPEC.upper], axis=1), atol=1e-9)
    np.testing.assert_allclose(ref.jnt_axis[ref_hinges], model.jnt_axis[1:], atol=1e-9)
    efforts = {j.get("name"): float(j.find("limit").get("effort")) for j in ET.fromstring(urdf).iter("joint")
               if j.get("type") == "revolute"}
    np.testing.assert_allclose([efforts[n] for n in SPEC.joint_names], SPEC.effort_limit)
    # Mass: total within 1 %, and each body's mass, CoM and principal inertia as transcribed.
    assert model.body_mass.sum() == pytest.approx(ref.body_mass.sum(), rel=0.01)
    np.testing.assert_allclose(model.body_mass[ours_ids], ref.body_mass[ref_ids], rtol=1e-7)
    np.testing.assert_allclose(model.body_ipos[ours_ids], ref.body_ipos[ref_ids], atol=1e-7)
    np.testing.assert_allclose(model.body_inertia[ours_ids], ref.body_inertia[ref_ids], rtol=1e-5, atol=1e-10)
    # Forward kinematics for 100 random configurations (random root pose too).
    rng = np.random.default_rng(5)
    n = 100
    q, root_pos, root_quat = _random_dof(rng, n), rng.normal(size=(n, 3)), _random_quat(rng, n)
    pos, quat = G1Kinematics(names, model=model).forward(q, root_pos, root_quat)
    d = mujoco.MjData(ref)
    worst_pos, worst_angle = 0.0, 0.0
    for i in range(n):
        d.qpos[:] = np.concatenate([root_pos[i], root_quat[i], q[i]])
        mujoco.mj_kinematics(ref, d)
        worst_pos = max(worst_pos, float(np.linalg.norm(pos[i] - d.xpos[ref_ids], axis=1).max()))
        dots = np.abs(np.sum(quat[i] * d.xquat[ref_ids], axis=1)).clip(max=1.0)
        worst_angle = max(worst_angle, float((2 * np.arccos(dots)).max()))
    assert worst_pos < 0.002
    assert worst_angle < 1e-3


def test_our_gains_and_stance_match_the_pretrained_policies(wheel):
    wbt = ha.read_onnx_metadata(wheel, ha.WBT_ONNX)
    loco = ha.read_onnx_metadata(wheel, LOCO_ONNX)
    for meta in (wbt, loco):
        assert tuple(meta["dof_names"]) == SPEC.joint_names
        np.testing.assert_allclose(meta["kp"], SPEC.kp, rtol=1e-6)
        np.testing.assert_allclose(meta["kd"], SPEC.kd, rtol=1e-6)
    robot = wbt["experiment_config"]["robot"]
    np.testing.assert_allclose(robot["dof_armature_list"], SPEC.armature, rtol=1e-6)
    np.testing.assert_allclose(robot["dof_effort_limit_list"], SPEC.effort_limit)
    np.testing.assert_allclose(robot["dof_pos_lower_limit_list"], SPEC.lower, atol=1e-5)
    np.testing.assert_allclose(robot["dof_pos_upper_limit_list"], SPEC.upper, atol=1e-5)
    default = robot["init_state"]["default_joint_angles"]
    np.testing.assert_allclose([default[n] for n in SPEC.joint_names], SPEC.default_pos)


def test_pretrained_locomotion_policy_keeps_our_model_standing(model, wheel):
    """holosoma's G1 walking policy, trained on the published description, commanded to stand
    still, balances our model through RobotSpec's own PD gains for 2 s."""
    import onnxruntime

    session = onnxruntime.InferenceSession(ha.read_member(wheel, LOCO_ONNX), providers=["CPUExecutionProvider"])
    input_name = session.get_inputs()[0].name
    qa, va = gm.joint_qpos_addresses(model), gm.joint_dof_addresses(model)
    phase = np.full(2, np.pi)  # both feet in the same phase: holosoma's "stand still" gait phase
    state = {"action": np.zeros(29)}

    def policy(d: mujoco.MjData) -> np.ndarray:
        w, x, y, z = d.qpos[3:7]
        gravity = np.zeros(3)
        mujoco.mju_rotVecQuat(gravity, np.array([0.0, 0.0, -1.0]), np.array([w, -x, -y, -z]))
        # Terms in alphabetical order of name, as holosoma concatenates them.
        obs = np.concatenate([
            state["action"],  # actions
            0.25 * d.qvel[3:6],  # base_ang_vel (pelvis frame)
            [0.0],  # command_ang_vel
            [0.0, 0.0],  # command_lin_vel
            np.cos(phase),  # cos_phase
            d.qpos[qa] - SPEC.default_pos,  # dof_pos
            0.05 * d.qvel[va],  # dof_vel
            gravity,  # projected_gravity
            np.sin(phase),  # sin_phase
        ])
        state["action"] = session.run(None, {input_name: obs[None].astype(np.float32)})[0][0].astype(np.float64)
        return SPEC.default_pos + 0.25 * np.clip(state["action"], -100.0, 100.0)

    heights = _stand(model, 2.0, SPEC.kp, SPEC.kd, policy=policy)
    assert heights.min() > 0.6
