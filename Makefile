# Two commands for a fresh machine with Python 3.11: `make demo` and `make test`.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV ?= .venv
BIN := $(VENV)/bin
# torch is pinned to the CPU build that pip finds on this disk, so pip never pulls a multi-GB CUDA build.
TORCH ?= torch==2.13.0

.PHONY: setup demo test lint clean

$(BIN)/scenebench: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet "$(TORCH)" -e ".[dev,ray]"
	touch $(BIN)/scenebench

setup: $(BIN)/scenebench

demo: setup
	$(BIN)/scenebench demo

test: setup
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -n 2 --dist loadfile -q

lint: setup
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) build *.egg-info
