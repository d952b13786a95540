# pendulab: the two commands of the README, and a third that refreshes notebook outputs.
#   make book      build the HTML book into _build/html (every notebook executed)
#   make test      ruff (lint and format), unit tests, nbval on every notebook
#   make refresh   re-execute the notebooks and store their outputs, then write the errata
#                  and glossary pages from them

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard book/*.ipynb))
MATHJAX := node_modules/mathjax/es5/tex-svg.js

.PHONY: book test lint refresh venv clean data

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

$(MATHJAX): package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $@

# One BLAS thread per process: pytest runs two workers on two cores.
export OPENBLAS_NUM_THREADS = 1
export OMP_NUM_THREADS = 1

test: $(STAMP)
	$(BIN)/ruff check pendulab tests benchmarks book
	$(BIN)/ruff format --check pendulab tests benchmarks book
	PENDULAB_CHECK_FIGURE_BOUNDS=1 $(BIN)/python -m pytest -n 2 --dist loadfile \
		--nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg

lint: $(STAMP)
	$(BIN)/ruff check pendulab tests benchmarks book
	$(BIN)/ruff format --check pendulab tests benchmarks book

# tests/html_checks.py checks the rendered pages (reprs, negative zeros, index columns, alt text,
# raw $...$); tests/offline_check.py loads every page in headless Chromium with no network (math
# rendered, images loaded, nothing wider than the column at 1400 px, search works, internal links
# resolve) and saves screenshots to _build/screenshots. Any finding fails `make book`
# (HTML_CHECKS_STRICT=0 only prints them).
HTML_CHECKS_STRICT ?= 1

book: $(STAMP) $(MATHJAX)
	rm -rf _build/html _build/.assets
	mkdir -p _build/.assets
	cp -r node_modules/mathjax/es5 _build/.assets/mathjax
	$(BIN)/jupyter-book build . --warningiserror --keep-going
	test -f _build/html/index.html
	$(BIN)/python tests/html_checks.py _build/html || test "$(HTML_CHECKS_STRICT)" != 1
	$(BIN)/python tests/offline_check.py _build/html || test "$(HTML_CHECKS_STRICT)" != 1

refresh: $(STAMP)
	$(BIN)/jupyter execute --inplace $(NOTEBOOKS)
	$(BIN)/python -m pendulab.errata

data: $(STAMP)
	$(BIN)/python -m pendulab synthesize data

clean:
	rm -rf _build
