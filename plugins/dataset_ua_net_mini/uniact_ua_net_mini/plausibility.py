"""What every synthesized UA-Net-mini clip satisfies, whatever its modality (checked by the tests with
the core's FK): a joint-speed cap under the 10 rad/s requirement, a margin inside the joint limits."""

MAX_JOINT_SPEED = 9.0  # rad/s; the hard requirement is 10
LIMIT_MARGIN = 0.02  # rad kept away from every joint limit
