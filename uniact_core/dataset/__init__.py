"""UA-Net-mini: the embedded multimodal benchmark (a procedural stand-in for the paper's UA-Net).

``format`` holds the on-disk layout (one JSON index + per-clip files), ``synth`` the builder
behind ``uniact data synth``; each modality's generator lives in its own module.
"""

from uniact_core.dataset.format import ClipRecord, Dataset, Sample

__all__ = ["ClipRecord", "Dataset", "Sample"]
