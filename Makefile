# Two entry points: `make paper` (the paper's figures) and `make test` (the suite).
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
OUT    ?= paper-figures

.PHONY: install paper test bench clean

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 11))' || \
		{ echo "tilldyn needs Python >= 3.11; set PYTHON=python3.11"; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $@

paper: install
	$(BIN)/tilldyn paper --out $(OUT) --force

test: install
	$(BIN)/python -m pytest -q

bench: install
	$(BIN)/python benchmarks/bench_kernel.py
	$(BIN)/python benchmarks/bench_paper.py
	$(BIN)/python benchmarks/bench_work_precision.py --quick

clean:
	rm -rf $(VENV) $(OUT) build src/*.egg-info
