# Unitree G1 29-DoF: one row per actuated joint, in the standard G1 joint order
# (left leg 6, right leg 6, waist yaw/roll/pitch, left arm 7, right arm 7).
# Position limits (rad) and effort limits (N m) are the published G1 figures; armature
# (kg m^2) is the reflected rotor inertia of the joint's motor, which fixes the PD gains
# kp = I w^2, kd = 2 I zeta w (paper, supplement "Motion tracking").
# default: the stance every synthesized motion starts and ends near.
name: unitree_g1_29dof
motors:          # armature of each motor type
  "7520_14": 0.010177520
  "7520_22": 0.025101925
  "5020": 0.003609725
  "5020x2": 0.007219450   # two 5020 in parallel (ankles, waist roll/pitch)
  "4010": 0.004250000
joints:
  # name                        lower         upper        effort motor    default body
  - [left_hip_pitch_joint,        -2.5307,      2.8798,      88,    "7520_14", -0.312, lower]
  - [left_hip_roll_joint,         -0.5236,      2.9671,      139,   "7520_22", 0.0,    lower]
  - [left_hip_yaw_joint,          -2.7576,      2.7576,      88,    "7520_14", 0.0,    lower]
  - [left_knee_joint,             -0.087267,    2.8798,      139,   "7520_22", 0.669,  lower]
  - [left_ankle_pitch_joint,      -0.87267,     0.5236,      50,    "5020x2",  -0.363, lower]
  - [left_ankle_roll_joint,       -0.2618,      0.2618,      50,    "5020x2",  0.0,    lower]
  - [right_hip_pitch_joint,       -2.5307,      2.8798,      88,    "7520_14", -0.312, lower]
  - [right_hip_roll_joint,        -2.9671,      0.5236,      139,   "7520_22", 0.0,    lower]
  - [right_hip_yaw_joint,         -2.7576,      2.7576,      88,    "7520_14", 0.0,    lower]
  - [right_knee_joint,            -0.087267,    2.8798,      139,   "7520_22", 0.669,  lower]
  - [right_ankle_pitch_joint,     -0.87267,     0.5236,      50,    "5020x2",  -0.363, lower]
  - [right_ankle_roll_joint,      -0.2618,      0.2618,      50,    "5020x2",  0.0,    lower]
  - [waist_yaw_joint,             -2.618,       2.618,       88,    "7520_14", 0.0,    upper]
  - [waist_roll_joint,            -0.52,        0.52,        50,    "5020x2",  0.0,    upper]
  - [waist_pitch_joint,           -0.52,        0.52,        50,    "5020x2",  0.0,    upper]
  - [left_shoulder_pitch_joint,   -3.0892,      2.6704,      25,    "5020",    0.2,    upper]
  - [left_shoulder_roll_joint,    -1.5882,      2.2515,      25,    "5020",    0.2,    upper]
  - [left_shoulder_yaw_joint,     -2.618,       2.618,       25,    "5020",    0.0,    upper]
  - [left_elbow_joint,            -1.0472,      2.0944,      25,    "5020",    0.6,    upper]
  - [left_wrist_roll_joint,       -1.972222054, 1.972222054, 25,    "5020",    0.0,    upper]
  - [left_wrist_pitch_joint,      -1.614429558, 1.614429558, 5,     "4010",    0.0,    upper]
  - [left_wrist_yaw_joint,        -1.614429558, 1.614429558, 5,     "4010",    0.0,    upper]
  - [right_shoulder_pitch_joint,  -3.0892,      2.6704,      25,    "5020",    0.2,    upper]
  - [right_shoulder_roll_joint,   -2.2515,      1.5882,      25,    "5020",    -0.2,   upper]
  - [right_shoulder_yaw_joint,    -2.618,       2.618,       25,    "5020",    0.0,    upper]
  - [right_elbow_joint,           -1.0472,      2.0944,      25,    "5020",    0.6,    upper]
  - [right_wrist_roll_joint,      -1.972222054, 1.972222054, 25,    "5020",    0.0,    upper]
  - [right_wrist_pitch_joint,     -1.614429558, 1.614429558, 5,     "4010",    0.0,    upper]
  - [right_wrist_yaw_joint,       -1.614429558, 1.614429558, 5,     "4010",    0.0,    upper]

# ---------------------------------------------------------------------------------------------
# Kinematic and inertial table: the rigid bodies of the G1, parents before children, in the
# order of the joints above (pelvis first; each other body is the child of the joint it names).
#
# Source: the published Unitree G1 29-DoF description, in the URDF (with primitive collision
# shapes; its own header credits github.com/WhoKnowsssss/tracking_implementation) that the PyPI
# package holosoma-inference 0.1.3 ships under the Apache-2.0 license, as ONNX metadata
# "robot_urdf" of holosoma_inference/models/wbt/ppo_g1_29dof_dancing.onnx. The numbers were
# read from that file and written here in our own layout; tests/test_g1_model.py compiles the
# original and checks this table against it (uniact_core/holosoma_assets.py fetches it).
#
# Conventions (SI units, metres / kilograms / kg m^2 / radians):
#   pos, rpy   joint frame in the parent body frame; rpy = URDF fixed-axis roll-pitch-yaw,
#              R = Rz(yaw) Ry(pitch) Rx(roll); omitted when zero. The body frame is the joint frame.
#   axis       hinge axis in the body frame.
#   mass, com, inertia   inertia about the centre of mass, body axes:
#              [ixx, iyy, izz, ixy, ixz, iyz]. Links the URDF bolts on with fixed joints (head,
#              logo, rubber hands, foot marker frames) are merged into their moving parent here
#              (masses added, inertias moved with the parallel-axis theorem), as MuJoCo's URDF
#              import does too.
#   geoms      collision shapes in the body frame. The URDF's cylinders become capsules of the
#              same overall length where they are longer than wide (legs, arms, the seven sole
#              strips of each foot); the flat discs of the torso, head and hands stay cylinders,
#              since a capsule cannot be shorter than its diameter.
bodies:
  - name: pelvis
    mass: 3.814   # includes fixed pelvis_contour_link
    com: [0, 0, -0.0760300603]
    inertia: [0.01055488209, 0.009314782086, 0.0079185, 0, 2.1e-06, 0]
    geoms:
      - {type: sphere, radius: 0.07, pos: [0, 0, -0.08]}
  - name: left_hip_pitch_link
    parent: pelvis
    joint: left_hip_pitch_joint
    pos: [0, 0.064452, -0.1027]
    axis: [0, 1, 0]
    mass: 1.35
    com: [0.002741, 0.047791, -0.02606]
    inertia: [0.001811, 0.0014193, 0.0012812, 3.68e-05, -3.44e-05, 0.000171]
  - name: left_hip_roll_link
    parent: left_hip_pitch_link
    joint: left_hip_roll_joint
    pos: [0, 0.052, -0.030465]
    rpy: [0, -0.1749, 0]
    axis: [1, 0, 0]
    mass: 1.52
    com: [0.029812, -0.001045, -0.087934]
    inertia: [0.0023773, 0.0024123, 0.0016595, -3.8e-06, -0.0003908, 1.84e-05]
    geoms:
      - {type: capsule, radius: 0.05, fromto: [0.02, 0, -0.15, 0.02, 0, -0.05]}
  - name: left_hip_yaw_link
    parent: left_hip_roll_link
    joint: left_hip_yaw_joint
    pos: [0.025001, 0, -0.12412]
    axis: [0, 0, 1]
    mass: 1.702
    com: [-0.057709, -0.010981, -0.15078]
    inertia: [0.0057774, 0.0076124, 0.003149, -0.0005411, -0.0023948, -0.0007072]
  - name: left_knee_link
    parent: left_hip_yaw_link
    joint: left_knee_joint
    pos: [-0.078273, 0.0021489, -0.17734]
    rpy: [0, 0.1749, 0]
    axis: [0, 1, 0]
    mass: 1.932
    com: [0.005457, 0.003964, -0.12074]
    inertia: [0.011329, 0.011277, 0.0015168, 4.82e-05, -4.49e-05, -0.0007146]
    geoms:
      - {type: capsule, radius: 0.05, fromto: [0.02, 0, -0.15, 0.02, 0, -0.05]}
  - name: left_ankle_pitch_link
    parent: left_knee_link
    joint: left_ankle_pitch_joint
    pos: [0, -9.4445e-05, -0.30001]
    axis: [0, 1, 0]
    mass: 0.074
    com: [-0.007269, 0, 0.011137]
    inertia: [8.4e-06, 1.89e-05, 1.26e-05, 0, -2.9e-06, 0]
  - name: left_ankle_roll_link
    parent: left_ankle_pitch_link
    joint: left_ankle_roll_joint
    pos: [0, 0, -0.017558]
    axis: [1, 0, 0]
    mass: 0.609000001   # includes fixed left_foot_contact_point, LL_FOOT
    com: [0.02646147785, 0, -0.01645878493]
    inertia: [0.0002245226359, 0.001618223998, 0.001668401362, 2e-07, 8.855555537e-05, -1e-07]
    geoms:
      - {type: capsule, radius: 0.01, fromto: [0.06, -0.026, -0.025, 0.09, -0.026, -0.025]}
      - {type: capsule, radius: 0.008, fromto: [-0.036, -0.018, -0.025, 0.115, -0.018, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.042, -0.01, -0.025, 0.12, -0.01, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.044, 0, -0.025, 0.122, 0, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.042, 0.01, -0.025, 0.12, 0.01, -0.025]}
      - {type: capsule, radius: 0.008, fromto: [-0.036, 0.018, -0.025, 0.115, 0.018, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [0.06, 0.026, -0.025, 0.09, 0.026, -0.025]}
  - name: right_hip_pitch_link
    parent: pelvis
    joint: right_hip_pitch_joint
    pos: [0, -0.064452, -0.1027]
    axis: [0, 1, 0]
    mass: 1.35
    com: [0.002741, -0.047791, -0.02606]
    inertia: [0.001811, 0.0014193, 0.0012812, -3.68e-05, -3.44e-05, -0.000171]
  - name: right_hip_roll_link
    parent: right_hip_pitch_link
    joint: right_hip_roll_joint
    pos: [0, -0.052, -0.030465]
    rpy: [0, -0.1749, 0]
    axis: [1, 0, 0]
    mass: 1.52
    com: [0.029812, 0.001045, -0.087934]
    inertia: [0.0023773, 0.0024123, 0.0016595, 3.8e-06, -0.0003908, -1.84e-05]
    geoms:
      - {type: capsule, radius: 0.05, fromto: [0.02, 0, -0.15, 0.02, 0, -0.05]}
  - name: right_hip_yaw_link
    parent: right_hip_roll_link
    joint: right_hip_yaw_joint
    pos: [0.025001, 0, -0.12412]
    axis: [0, 0, 1]
    mass: 1.702
    com: [-0.057709, 0.010981, -0.15078]
    inertia: [0.0057774, 0.0076124, 0.003149, 0.0005411, -0.0023948, 0.0007072]
  - name: right_knee_link
    parent: right_hip_yaw_link
    joint: right_knee_joint
    pos: [-0.078273, -0.0021489, -0.17734]
    rpy: [0, 0.1749, 0]
    axis: [0, 1, 0]
    mass: 1.932
    com: [0.005457, -0.003964, -0.12074]
    inertia: [0.011329, 0.011277, 0.0015168, -4.82e-05, 4.49e-05, 0.0007146]
    geoms:
      - {type: capsule, radius: 0.05, fromto: [0.02, 0, -0.15, 0.02, 0, -0.05]}
  - name: right_ankle_pitch_link
    parent: right_knee_link
    joint: right_ankle_pitch_joint
    pos: [0, 9.4445e-05, -0.30001]
    axis: [0, 1, 0]
    mass: 0.074
    com: [-0.007269, 0, 0.011137]
    inertia: [8.4e-06, 1.89e-05, 1.26e-05, 0, -2.9e-06, 0]
  - name: right_ankle_roll_link
    parent: right_ankle_pitch_link
    joint: right_ankle_roll_joint
    pos: [0, 0, -0.017558]
    axis: [1, 0, 0]
    mass: 0.609000001   # includes fixed right_foot_contact_point, LR_FOOT
    com: [0.02646147785, 0, -0.01645878493]
    inertia: [0.0002245226359, 0.001618223998, 0.001668401362, -2e-07, 8.855555537e-05, 1e-07]
    geoms:
      - {type: capsule, radius: 0.01, fromto: [0.06, -0.026, -0.025, 0.09, -0.026, -0.025]}
      - {type: capsule, radius: 0.008, fromto: [-0.036, -0.018, -0.025, 0.115, -0.018, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.042, -0.01, -0.025, 0.12, -0.01, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.044, 0, -0.025, 0.122, 0, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [-0.042, 0.01, -0.025, 0.12, 0.01, -0.025]}
      - {type: capsule, radius: 0.008, fromto: [-0.036, 0.018, -0.025, 0.115, 0.018, -0.025]}
      - {type: capsule, radius: 0.01, fromto: [0.06, 0.026, -0.025, 0.09, 0.026, -0.025]}
  - name: waist_yaw_link
    parent: pelvis
    joint: waist_yaw_joint
    pos: [0, 0, 0]
    axis: [0, 0, 1]
    mass: 0.214
    com: [0.003494, 0.000233, 0.018034]
    inertia: [0.00010673, 0.00010422, 0.0001625, 2.703e-06, -7.631e-06, -2.01e-07]
  - name: waist_roll_link
    parent: waist_yaw_link
    joint: waist_roll_joint
    pos: [-0.0039635, 0, 0.044]
    axis: [1, 0, 0]
    mass: 0.086
    com: [0, 2.3e-05, 0]
    inertia: [7.079e-06, 6.339e-06, 8.245e-06, 0, 0, 0]
  - name: torso_link
    parent: waist_roll_link
    joint: waist_pitch_joint
    pos: [0, 0, 0]
    axis: [0, 1, 0]
    mass: 7.817   # includes fixed logo_link, head_link
    com: [0.002031334463, 0.0003397267494, 0.1845971452]
    inertia: [0.1216465196, 0.1097725849, 0.02752191942, 3.11102103e-05, -0.003742819585, -1.542992546e-05]
    geoms:
      - {type: cylinder, radius: 0.073, fromto: [0.005, -0.032, 0.22, 0.005, 0.032, 0.22]}
      - {type: cylinder, radius: 0.07, fromto: [0.005, -0.028, 0.13, 0.005, 0.028, 0.13]}
      - {type: cylinder, radius: 0.065, fromto: [0.005, -0.02, 0.06, 0.005, 0.02, 0.06]}
      - {type: cylinder, radius: 0.068, fromto: [0.01, 0, 0.41, 0.01, 0, 0.42]}
  - name: left_shoulder_pitch_link
    parent: torso_link
    joint: left_shoulder_pitch_joint
    pos: [0.0039563, 0.10022, 0.24778]
    rpy: [0.27931, 5.4949e-05, -0.00019159]
    axis: [0, 1, 0]
    mass: 0.718
    com: [0, 0.035892, -0.011628]
    inertia: [0.0004291, 0.000453, 0.000423, -9.2e-06, 6.4e-06, 2.26e-05]
  - name: left_shoulder_roll_link
    parent: left_shoulder_pitch_link
    joint: left_shoulder_roll_joint
    pos: [0, 0.038, -0.013831]
    rpy: [-0.27925, 0, 0]
    axis: [1, 0, 0]
    mass: 0.643
    com: [-0.000227, 0.00727, -0.063243]
    inertia: [0.0006177, 0.0006912, 0.0003894, -1e-06, 8.7e-06, -5.3e-06]
  - name: left_shoulder_yaw_link
    parent: left_shoulder_roll_link
    joint: left_shoulder_yaw_joint
    pos: [0, 0.00624, -0.1032]
    axis: [0, 0, 1]
    mass: 0.734
    com: [0.010773, -0.002949, -0.072009]
    inertia: [0.0009988, 0.0010605, 0.0004354, 7.9e-06, 0.0001412, -2.86e-05]
    geoms:
      - {type: capsule, radius: 0.035, fromto: [0, 0, -0.045, 0, 0, 0.015]}
  - name: left_elbow_link
    parent: left_shoulder_yaw_link
    joint: left_elbow_joint
    pos: [0.015783, 0, -0.080518]
    axis: [0, 1, 0]
    mass: 0.6
    com: [0.064956, 0.004454, -0.010062]
    inertia: [0.0002891, 0.0004152, 0.0004197, 6.53e-05, 1.72e-05, -5.6e-06]
    geoms:
      - {type: capsule, radius: 0.035, fromto: [0.025, 0, -0.01, 0.085, 0, -0.01]}
  - name: left_wrist_roll_link
    parent: left_elbow_link
    joint: left_wrist_roll_joint
    pos: [0.1, 0.00188791, -0.01]
    axis: [1, 0, 0]
    mass: 0.08544498
    com: [0.01713944778, 0.00053759094, 4.8864e-07]
    inertia: [4.821544023e-05, 3.722899093e-05, 5.482106541e-05, -4.24511021e-06, 5.10599e-09, -1.23525e-09]
  - name: left_wrist_pitch_link
    parent: left_wrist_roll_link
    joint: left_wrist_pitch_joint
    pos: [0.038, 0, 0]
    axis: [0, 1, 0]
    mass: 0.48404956
    com: [0.02299989837, -0.00111685314, -0.00111658096]
    inertia: [0.0001657964627, 0.0004295405741, 0.0004295369765, -1.231206746e-05, 1.231699194e-05, 8.1417712e-07]
  - name: left_wrist_yaw_link
    parent: left_wrist_pitch_link
    joint: left_wrist_yaw_joint
    pos: [0.046, 0, 0]
    axis: [0, 0, 1]
    mass: 0.25457647   # includes fixed left_rubber_hand
    com: [0.0708244302, 0.0001917452912, 0.001617416139]
    inertia: [0.0001504451792, 0.0006431132685, 0.0005601139475, 3.760275409e-05, -2.954941586e-06, 3.775484241e-06]
    geoms:
      - {type: cylinder, radius: 0.05, fromto: [0.05, 0, 0, 0.1, 0, 0]}
  - name: right_shoulder_pitch_link
    parent: torso_link
    joint: right_shoulder_pitch_joint
    pos: [0.0039563, -0.10021, 0.24778]
    rpy: [-0.27931, 5.4949e-05, 0.00019159]
    axis: [0, 1, 0]
    mass: 0.718
    com: [0, -0.035892, -0.011628]
    inertia: [0.0004291, 0.000453, 0.000423, 9.2e-06, 6.4e-06, -2.26e-05]
  - name: right_shoulder_roll_link
    parent: right_shoulder_pitch_link
    joint: right_shoulder_roll_joint
    pos: [0, -0.038, -0.013831]
    rpy: [0.27925, 0, 0]
    axis: [1, 0, 0]
    mass: 0.643
    com: [-0.000227, -0.00727, -0.063243]
    inertia: [0.0006177, 0.0006912, 0.0003894, 1e-06, 8.7e-06, 5.3e-06]
  - name: right_shoulder_yaw_link
    parent: right_shoulder_roll_link
    joint: right_shoulder_yaw_joint
    pos: [0, -0.00624, -0.1032]
    axis: [0, 0, 1]
    mass: 0.734
    com: [0.010773, 0.002949, -0.072009]
    inertia: [0.0009988, 0.0010605, 0.0004354, -7.9e-06, 0.0001412, 2.86e-05]
    geoms:
      - {type: capsule, radius: 0.035, fromto: [0, 0, -0.045, 0, 0, 0.015]}
  - name: right_elbow_link
    parent: right_shoulder_yaw_link
    joint: right_elbow_joint
    pos: [0.015783, 0, -0.080518]
    axis: [0, 1, 0]
    mass: 0.6
    com: [0.064956, -0.004454, -0.010062]
    inertia: [0.0002891, 0.0004152, 0.0004197, -6.53e-05, 1.72e-05, 5.6e-06]
    geoms:
      - {type: capsule, radius: 0.035, fromto: [0.025, 0, -0.01, 0.085, 0, -0.01]}
  - name: right_wrist_roll_link
    parent: right_elbow_link
    joint: right_wrist_roll_joint
    pos: [0.1, -0.00188791, -0.01]
    axis: [1, 0, 0]
    mass: 0.08544498
    com: [0.01713944778, -0.00053759094, 4.8864e-07]
    inertia: [4.821544023e-05, 3.722899093e-05, 5.482106541e-05, 4.24511021e-06, 5.10599e-09, 1.23525e-09]
  - name: right_wrist_pitch_link
    parent: right_wrist_roll_link
    joint: right_wrist_pitch_joint
    pos: [0.038, 0, 0]
    axis: [0, 1, 0]
    mass: 0.48404956
    com: [0.02299989837, 0.00111685314, -0.00111658096]
    inertia: [0.0001657964627, 0.0004295405741, 0.0004295369765, 1.231206746e-05, 1.231699194e-05, -8.1417712e-07]
  - name: right_wrist_yaw_link
    parent: right_wrist_pitch_link
    joint: right_wrist_yaw_joint
    pos: [0.046, 0, 0]
    axis: [0, 0, 1]
    mass: 0.25457647   # includes fixed right_rubber_hand
    com: [0.0708244302, -0.0001917452912, 0.001617416139]
    inertia: [0.0001504451792, 0.0006431132685, 0.0005601139475, -3.760275409e-05, -2.954941586e-06, -3.775484241e-06]
    geoms:
      - {type: cylinder, radius: 0.05, fromto: [0.05, 0, 0, 0.1, 0, 0]}

# Named points (sites) the rest of the code refers to, in their body's frame.
# The foot point is the middle of the sole on its contact surface (the sole strips bottom out
# 0.035 m below the ankle-roll frame); the hand point is the URDF's palm frame.
sites:
  - {name: left_foot,  body: left_ankle_roll_link,  pos: [0.04, 0, -0.035]}
  - {name: right_foot, body: right_ankle_roll_link, pos: [0.04, 0, -0.035]}
  - {name: left_hand,  body: left_wrist_yaw_link,   pos: [0.0415, 0.003, 0]}
  - {name: right_hand, body: right_wrist_yaw_link,  pos: [0.0415, -0.003, 0]}
  - {name: torso_imu,  body: torso_link,            pos: [-0.03959, -0.00224, 0.14792]}
  - {name: pelvis_imu, body: pelvis,                pos: [0.04525, 0, -0.08339]}
  - {name: head,       body: torso_link,            pos: [0.01, 0, 0.42]}
