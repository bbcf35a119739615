# The README's commands. Every target creates .venv first when it is missing.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
# One thread per process: on a shared 2-core machine torch/BLAS thread pools fight each other.
export OMP_NUM_THREADS ?= 1
export MKL_NUM_THREADS ?= 1

.PHONY: setup test test-fast lint typecheck bench tune clean clean-kernels

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	# torch first, pinned: the CPU wheel on this machine's disk (a bare `torch` pulls CUDA).
	$(PY) -m pip install --quiet "torch==2.13.0"
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

# The suite on both cores (pytest-xdist, from the dev extras); TEST_WORKERS=0 runs it in one
# process. A test file stays on one worker (--dist loadfile): its module fixtures (a PPO training,
# a 40-trial study, a batch of tune.py processes) then run once, not once per worker.
TEST_WORKERS ?= 2
PYTEST_XDIST := -n $(TEST_WORKERS) --dist loadfile

test: $(STAMP)
	$(PY) -m pytest -q $(PYTEST_XDIST) --durations=15

# The main job: the default study (Pendubot fuzzy swing-up) on the embedded SQLite runs/optuna.db.
# Pass options through ARGS, e.g. make tune ARGS="--task dr106-step --controller fpid".
tune: $(STAMP)
	$(PY) scripts/tune.py $(ARGS)

# The quick half of the suite (everything not marked slow): under a minute here.
test-fast: $(STAMP)
	$(PY) -m pytest -q $(PYTEST_XDIST) -m "not slow"

lint: $(STAMP) typecheck
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	# the layers and no import cycles (pyproject.toml's [tool.importlinter]), on the same tree
	cd $(TYPECHECK) && PYTHONPATH=. ../../$(VENV)/bin/lint-imports ../../pyproject.toml

# mypy cannot follow the editable install's import hook, so it checks a tree of links that lays
# the top-level folders out as the installed fuzzygym.* packages.
TYPECHECK := build/typecheck
typecheck: $(STAMP)
	mkdir -p $(TYPECHECK)/fuzzygym
	touch $(TYPECHECK)/fuzzygym/__init__.py
	for p in envs controllers evaluation tuners baselines leaderboard bench models tuned; do ln -sfn ../../../$$p $(TYPECHECK)/fuzzygym/$$p; done
	cd $(TYPECHECK) && ../../$(VENV)/bin/mypy --config-file ../../pyproject.toml -p fuzzygym

bench: $(STAMP)
	$(PY) -m pip install --quiet -e ".[bench]"
	$(PY) scripts/bench.py envs
	$(PY) scripts/bench.py fuzzy
	$(PY) scripts/bench.py tune
	$(PY) scripts/bench.py leaderboard
	$(PY) scripts/bench.py pymunk

clean: clean-kernels
	rm -rf $(VENV) .pytest_cache

# numba's compiled kernels in __pycache__: a cached kernel does not notice edits to other files
# that it calls, so a developer's checkout can run stale machine code (seen once, as a failing
# exactness test): run this after editing compiled code.
clean-kernels:
	find . -path ./$(VENV) -prune -o \( -name '*.nbi' -o -name '*.nbc' \) -print0 | xargs -0 rm -f
