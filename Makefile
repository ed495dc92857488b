# granchain: `make demo` sets everything up and runs the paper's six-sphere chain;
# `make test` sets up (when needed), lints and runs the tests.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
BUILD := build/msg_defs
# DDS traffic stays on this machine unless the user says otherwise.
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST
export NUMBA_CACHE_DIR ?= $(CURDIR)/build/numba-cache
export MPLBACKEND ?= Agg
# Reference solutions of the accuracy benchmark and tests (recomputed when missing).
export GRANCHAIN_CACHE ?= $(CURDIR)/build/reference-cache

.PHONY: setup demo test test-hard lint bench clean

setup: $(VENV)/.installed

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(VENV)/.deps: requirements.txt | $(BIN)/python
	$(BIN)/pip install --quiet -r requirements.txt
	$(BIN)/rerun analytics disable >/dev/null 2>&1 || true
	touch $@

# The interface package granchain_msgs, built with plain CMake into the venv's ROS prefix.
$(VENV)/.msgs: $(VENV)/.deps msg_defs/CMakeLists.txt msg_defs/package.xml $(wildcard msg_defs/msg/*.msg msg_defs/srv/*.srv)
	rm -rf $(BUILD) && mkdir -p build
	AMENT_PREFIX_PATH=$(abspath $(VENV)) PATH=$(abspath $(BIN)):$$PATH cmake -S msg_defs -B $(BUILD) \
		-DCMAKE_PREFIX_PATH=$(abspath $(VENV)) -DCMAKE_INSTALL_PREFIX=$(abspath $(VENV)) \
		-DPython3_EXECUTABLE=$(abspath $(BIN))/python -DBUILD_TESTING=OFF >$(BUILD).log 2>&1 \
		|| { tail -40 $(BUILD).log; exit 1; }
	cmake --build $(BUILD) -j2 >>$(BUILD).log 2>&1 || { tail -40 $(BUILD).log; exit 1; }
	cmake --install $(BUILD) >>$(BUILD).log 2>&1 || { tail -40 $(BUILD).log; exit 1; }
	touch $@

$(VENV)/.installed: $(VENV)/.msgs setup.py package.xml
	$(BIN)/pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

demo: setup
	$(BIN)/granchain run paper-6 --out paper-6.npz --plot paper-6.png

lint: setup
	$(BIN)/ruff check granchain_ros tests
	$(BIN)/ruff format --check granchain_ros tests

# Foxglove's own JavaScript client for tests/nodes/test_foxglove.py, from its committed package-lock.json.
FOXGLOVE_CLIENT := tests/foxglove_client
$(FOXGLOVE_CLIENT)/node_modules/.package-lock.json: $(FOXGLOVE_CLIENT)/package-lock.json
	cd $(FOXGLOVE_CLIENT) && npm ci --no-audit --no-fund --silent

test: setup lint $(FOXGLOVE_CLIENT)/node_modules/.package-lock.json
	$(BIN)/python -m pytest -q -n 2 --dist loadfile --durations=15

test-hard: setup
	$(BIN)/python -m pytest -q -m hard -s

bench: setup
	$(BIN)/granchain bench throughput

clean:
	rm -rf $(VENV) build
