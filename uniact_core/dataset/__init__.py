"""UA-Net-mini and the dataset format: on-disk layout, synthesis, real-format import/export, noise,
composition. Imports the core (motion, robot, kinematics, rotations), never a plugin.

UA-Net-mini is the embedded multimodal benchmark (a procedural stand-in for the paper's UA-Net).
``format`` holds the on-disk layout (one JSON index + per-clip files), ``synth`` the builder
behind ``uniact data synth``; each modality's generator lives in its own module.
"""

from uniact_core.dataset.format import ClipRecord, Dataset, Sample

__all__ = ["ClipRecord", "Dataset", "Sample"]
