# Two commands on a fresh machine: `make reproduce` (the study), `make test` (the tests).
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: reproduce test bench report ci-report clean

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "needs $(PYTHON) on PATH (or make PYTHON=/path/to/python3.11)"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip>=24"
	$(BIN)/python -m pip install --quiet -e ".[workflow,test]"
	touch $(STAMP)

reproduce: $(STAMP)
	$(BIN)/snakemake --cores all --printshellcmds

test: $(STAMP)
	$(BIN)/python -m pytest

bench: $(STAMP)
	$(BIN)/snakemake --cores all results/benchmarks/engine.csv

report: $(STAMP)
	$(BIN)/snakemake --cores all --report results/report.html

# the CI benchmark report: the tiny study and a small engine benchmark, in Markdown
ci-report: $(STAMP)
	$(BIN)/snakemake --cores all results/benchmark_report.md --configfile config/test.yaml
	@cat results/benchmark_report.md

clean:
	rm -rf results/gestures results/targets results/tables results/figures results/benchmarks logs .snakemake
