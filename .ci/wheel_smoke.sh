#!/usr/bin/env bash
# CI: every distribution builds a wheel, and a non-editable install of those wheels in a fresh
# virtual environment (outside the source tree, no UNIACT_MODELS) lists its plugins, shows the
# vocabulary and generates a motion with the shipped models (installed by the uniact wheel under
# {prefix}/share/uniact/models).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_PY=${BUILD_PY:-$ROOT/.venv/bin/python}  # any Python with pip and setuptools>=68
WORK=$(mktemp -d "${TMPDIR:-/tmp}/uniact-wheels.XXXXXX")
trap 'rm -rf "$WORK"' EXIT

echo "== building wheels"
dists=(. plugins/*/)
"$BUILD_PY" -m pip wheel -q --no-deps --no-build-isolation -w "$WORK/wheels" "${dists[@]}"
ls "$WORK/wheels"
[ "$(ls "$WORK"/wheels/*.whl | wc -l)" -eq "${#dists[@]}" ] || { echo "CI: expected ${#dists[@]} wheels" >&2; exit 1; }

echo "== installing them into a fresh venv"
python3 -m venv "$WORK/venv"
PY=$WORK/venv/bin/python
# torch first, pinned to the CPU wheel (a bare requirement would pull a CUDA build).
"$PY" -m pip install -q torch==2.13.0
"$PY" -m pip install -q "$WORK"/wheels/*.whl

echo "== running from outside the source tree"
cd "$WORK"
unset PYTHONPATH UNIACT_MODELS UNIACT_LOAD_PLUGINS UNIACT_DISABLE_PLUGIN_AUTOLOAD
export HF_HUB_OFFLINE=1 TRANSFORMERS_OFFLINE=1 UNIACT_CACHE="$WORK/cache"
UNIACT=$WORK/venv/bin/uniact
"$PY" - <<'PY'
import uniact_core, uniact_core.paths as paths
assert "site-packages" in uniact_core.__file__, uniact_core.__file__
assert paths.models_dir() == paths.installed_models(), paths.models_dir()
print("core at", uniact_core.__file__, "; models at", paths.models_dir())
PY
"$UNIACT" plugins
"$UNIACT" plugins --json > plugins.json
"$PY" - <<'PY'
import json
report = json.load(open("plugins.json"))
assert not report["failures"], report["failures"]
assert not report["vocabulary_error"], report["vocabulary_error"]
print("plugins:", ", ".join(sorted(p["name"] for p in report["plugins"])))
PY
"$UNIACT" vocab
"$UNIACT" vocab --model "$("$PY" -c 'import uniact_core.paths as p; print(p.models_dir() / "generator")')" > /dev/null
"$UNIACT" generate --text "wave the right hand twice" --seconds 3 --seed 0 --out wave.npz
"$PY" -c "from uniact_core.motion import MotionClip; c = MotionClip.load('wave.npz'); assert c.num_frames > 10, c.num_frames; print('generated', c.num_frames, 'frames')"
# the shipped generator walks on the installed speed codes (models/tokenizers/trajectory-speed)
echo '{"waypoints": [[0, 0], [1.5, 0], [1.5, 1.5]], "speed": 0.6}' > path.json
"$UNIACT" generate --trajectory path.json --seconds 3 --seed 0 --out walk.npz
"$PY" -c "from uniact_core.motion import MotionClip; c = MotionClip.load('walk.npz'); assert c.num_frames > 10, c.num_frames; print('walked', c.num_frames, 'frames')"
echo "CI: wheel smoke test passed"
