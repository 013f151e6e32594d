"""The dataset format: on-disk layout, real-format import/export, the real corpus, noise and
composition. Imports the core (motion, robot, kinematics, rotations), never a plugin.

UA-Net-mini, the procedural benchmark built on it, is the plugin ``plugins/dataset_ua_net_mini``.
``format`` holds the on-disk layout (one JSON index + per-clip files), ``formats`` the real
motion formats (import/export), ``real`` the real G1 corpus, ``noise`` and ``compose`` the
paper's noise model and instruction composition.
"""

from uniact_core.dataset.format import ClipRecord, Dataset, Sample

__all__ = ["ClipRecord", "Dataset", "Sample"]
