# Two commands on a fresh machine: `make reproduce` (the study), `make test` (the tests).
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: reproduce paper test docs bench report ci-report compare sweep readme clean

$(STAMP): pyproject.toml Makefile
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "needs $(PYTHON) on PATH (or make PYTHON=/path/to/python3.11)"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip>=24"
	$(BIN)/python -m pip install --quiet -e ".[workflow,test,docs,interop]"
	@# the comparison peers the study reports (Blender's bpy), where PyPI has a wheel for
	@# this platform; elsewhere the study says on each Blender row that it was not run
	@if $(BIN)/python -m dppla_bench.compression.peers.wheels; then \
	    $(BIN)/python -m pip install --quiet -e ".[peers]"; \
	else \
	    echo "make: no bpy wheel here: the blender_* rows of results/tables/rate_distortion.csv will read 'Blender not available'"; \
	fi
	@# numba's disk cache sits beside the package (src/, an editable install): compiled here,
	@# once, the kernels load in well under a second in every later run, the first command included
	@echo "make: compiling the selection kernels once (about a minute; kept on disk for every later run)"
	@$(BIN)/python -c "from dppla_bench.methods import warm_up; warm_up()"
	touch $(STAMP)

TIMED := $(BIN)/python -m dppla_bench.study.pipeline.timed

reproduce: $(STAMP)
	$(TIMED) results/benchmarks/runs.csv reproduce -- $(BIN)/snakemake --cores all --printshellcmds
	$(BIN)/python -m dppla_bench.study.reporting.jobs results
	$(BIN)/snakemake --cores all results/paper.pdf

# the reproduction paper (and whatever of the study it needs); after `make reproduce`
# it is rebuilt only to quote that run's wall time
paper: $(STAMP)
	$(BIN)/snakemake --cores all results/paper.pdf

# a sweep of config/sweeps/NAME.yaml, on CONFIG (default: the whole study)
CONFIG ?= config/config.yaml
sweep: $(STAMP)
	@test -n "$(NAME)" || { echo "usage: make sweep NAME=<name of a file in config/sweeps/> [CONFIG=config/test.yaml]"; exit 2; }
	$(TIMED) results/benchmarks/runs.csv "sweep $(NAME) $(CONFIG)" -- $(BIN)/snakemake --cores all --configfile $(CONFIG) --config sweep=$(NAME)

# the test modules spread over the CPUs (pytest-xdist; tests/conftest.py keeps a module, and
# the modules sharing the tiny study's run, on one worker): TEST_WORKERS=0 runs them in turn
TEST_WORKERS ?= auto
test: $(STAMP)
	$(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup

# the documentation site into site/ (mkdocs-material, mkdocstrings; offline, --strict: a broken
# link or reference is an error); the schemes' table, the command-line reference and the plan's
# tables are generated from the code at build time (docs/hooks.py)
DOCS_STAMP := $(VENV)/.installed-docs
$(DOCS_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e ".[docs]"
	touch $(DOCS_STAMP)

docs: $(DOCS_STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --site-dir site

bench: $(STAMP)
	$(BIN)/snakemake --cores all results/benchmarks/engine.csv

# the README's measured numbers, the paper's first page and the two study figures, from results/
# (see src/dppla_bench/study/readme.py)
readme: $(STAMP)
	$(BIN)/python -m dppla_bench.study.reporting.readme
	$(BIN)/python -m dppla_bench.study.reporting.paper page results/paper.pdf docs/paper-page1.png
	cp results/figures/fig3_correlation_vs_rate.png results/figures/verdicts.png docs/

report: $(STAMP)
	$(BIN)/snakemake --cores all --report results/report.html

# the CI benchmark report: the tiny study and a small engine benchmark, in Markdown; then
# the speed of HEAD against its first parent (make compare)
ci-report: $(STAMP)
	$(BIN)/snakemake --cores all results/benchmark_report.md --configfile config/test.yaml
	@cat results/benchmark_report.md
	@$(MAKE) --no-print-directory compare

# the speed of two commits, measured in one run: make compare BASE=<rev> HEAD=<rev>
# (default: HEAD against its first parent; HEAD=. is the working tree as it is)
BASE ?= HEAD^1
HEAD ?= HEAD
REPEATS ?= 5
compare: $(STAMP)
	$(BIN)/python -m dppla_bench.study.reporting.compare --base "$(BASE)" --head "$(HEAD)" --repeats $(REPEATS)

clean:
	rm -rf results/gestures results/targets results/tables results/figures results/synthesis results/logs results/benchmarks results/paper results/paper.pdf .snakemake
