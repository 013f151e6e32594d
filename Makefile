# UniAct: `make demo` installs and runs the main job; `make test` installs and runs the tests.
VENV ?= .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
PLUGINS := plugins/modality_text plugins/modality_motion plugins/modality_music plugins/modality_trajectory plugins/tracker_beyondmimic

.PHONY: install demo test bench clean

$(PY):
	python3 -m venv $(VENV)

# torch first, pinned to the CPU wheel: a bare `torch` requirement would pull a CUDA build.
install: $(PY)
	@$(PY) -c "import torch" 2>/dev/null || $(PIP) install -q torch==2.13.0
	$(PIP) install -q -e '.[test]' $(foreach p,$(PLUGINS),-e $(p))
	@# The pretrained holosoma G1 policies (Apache-2.0): one `pip download --no-deps` into the cache, never at run time.
	$(PY) -c "from uniact_core.holosoma_assets import holosoma_wheel; print('holosoma wheel:', holosoma_wheel())"

demo: install
	$(VENV)/bin/uniact plugins
	$(VENV)/bin/uniact vocab

test: install
	$(PY) -m pytest -q

bench: install
	$(PY) bench/bench_fsq.py

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info plugins/*/*.egg-info
