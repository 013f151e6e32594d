"""The real G1 motion corpus: human motion capture shipped in PyPI packages, retargeted to the G1
with holosoma-retargeting (in a virtual environment of its own), split by source.

May import the core; never a plugin. ``holosoma_worker.py`` runs in the retargeter's environment."""
