# The two commands: `make book` builds the website, `make test` runs every test.
# Both set everything up on a fresh machine: a virtual environment in .venv with the locked
# dependencies (requirements-<audience>.lock, see `make lock`) and the package, and the site's own copy
# of MathJax.

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
UV_VERSION := 0.13.15
PORT ?= 8000
SOLUTIONS ?= show
# The editions: English (the source, at the site's root) and Czech (from locale/cs, in cs/).
LANGUAGES ?= en cs
# Where the site will be served from: each chapter's .ipynb download installs the package from there.
SITE_URL ?= http://127.0.0.1:$(PORT)/
# The book's repository (https://github.com/OWNER/REPO): edit-this-page and open-an-issue buttons, and what
# the launch buttons open. No repository buttons unless set.
REPO_URL ?=
# Launch buttons for a course's JupyterHub, a BinderHub or Colab: off unless set (they need REPO_URL).
JUPYTERHUB_URL ?=
BINDERHUB_URL ?=
COLAB_URL ?=
LAB_PORT ?= 8888
LAB_ARGS ?=

# Off-screen rendering through EGL (Mesa): without it VTK first tries X and its warning leaks into pages.
export VTK_DEFAULT_OPENGL_WINDOW := vtkEGLRenderWindow
export PYVISTA_OFF_SCREEN := true
export PYDEVD_DISABLE_FILE_VALIDATION := 1
export JUPYTER_PLATFORM_DIRS := 1


.PHONY: help book pdf pdfdeps test-pdf catalogues test test-fast serve lab bench lock page sysdeps renderdeps venv assets clean

help:
	@echo "make book     build the website into _build/html (executes every chapter)"
	@echo "make pdf      the PDF editions into _build/pdf (lecturer's and student's, per language), linked from the site"
	@echo "make test     every test: unit, property, doctests, ledger, strict build, browser, the PDFs"
	@echo "make test-pdf   make pdf, then the PDFs' tests (tests/pdf)"
	@echo "make test-fast   the unit, property and doctests, the ledger and the checkers (no build, no browser)"
	@echo "make serve    serve _build/html on http://127.0.0.1:$(PORT)/"
	@echo "make lab      open the chapters as notebooks in JupyterLab"
	@echo "make bench    the benchmarks against the peer libraries (ratios; about 2 minutes)"
	@echo "make catalogues   after changing the English text: update locale/cs (changed entries become fuzzy)"
	@echo "make book LANGUAGES=en   only the English edition (faster while writing)"
	@echo "make book SOLUTIONS=hide   the student edition: no solutions in the HTML"
	@echo "make book SITE_URL=https://course.example/book/   where the site will be served (notebooks install from there)"
	@echo "make book REPO_URL=https://github.com/OWNER/REPO   edit-this-page and open-an-issue buttons"
	@echo "make book REPO_URL=... JUPYTERHUB_URL=https://hub.example   launch buttons (also BINDERHUB_URL, COLAB_URL)"

$(BIN)/activate:
	$(PYTHON) -m venv $(VENV)

# One lock per audience, each compiled from pyproject.toml (its extras and dependency groups) by
# `make lock`: the book build, the lab, the benchmarks, and the tests. The test lock is the union of the
# others (make test builds the book and starts the lab), so `make test` syncs .venv to exactly that lock;
# `make book`, `make lab` and `make bench` only add what their own lock holds, and never remove anything.
LOCK_GROUPS := book lab bench test
UV := $(BIN)/uv
UV_PIP := $(UV) pip
UV_COMPILE := $(UV_PIP) compile --quiet --python $(BIN)/python --generate-hashes pyproject.toml

$(VENV)/.uv-$(UV_VERSION): | $(BIN)/activate
	$(BIN)/python -m pip install --quiet --disable-pip-version-check "uv==$(UV_VERSION)"
	touch $@

$(VENV)/.installed-test: requirements-test.lock pyproject.toml | $(VENV)/.uv-$(UV_VERSION)
	$(UV_PIP) sync --quiet --python $(BIN)/python requirements-test.lock
	$(UV_PIP) install --quiet --python $(BIN)/python --no-deps -e .
	touch $@ $(foreach g,book lab bench,$(VENV)/.installed-$(g))

$(VENV)/.installed-%: requirements-%.lock pyproject.toml | $(VENV)/.uv-$(UV_VERSION)
	$(UV_PIP) install --quiet --python $(BIN)/python --require-hashes -r $<
	$(UV_PIP) install --quiet --python $(BIN)/python --no-deps -e .
	touch $@

# Everything (the test lock): what `make test` and the development loop use.
venv: $(VENV)/.installed-test

node_modules/mathjax/es5/tex-chtml.js: package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $@

book/_static/mathjax/tex-chtml.js: node_modules/mathjax/es5/tex-chtml.js
	rm -rf book/_static/mathjax
	mkdir -p book/_static
	cp -r node_modules/mathjax/es5 book/_static/mathjax

assets: book/_static/mathjax/tex-chtml.js

book: $(VENV)/.installed-book assets renderdeps
	@if [ -n "$${CI:-}" ]; then echo "CI: clean build (no execution cache)"; rm -rf _build; fi
	for lang in $(LANGUAGES); do \
	  $(BIN)/python tools/build_book.py --language $$lang --solutions $(SOLUTIONS) --site-url "$(SITE_URL)" \
	    --jupyterhub-url "$(JUPYTERHUB_URL)" --binderhub-url "$(BINDERHUB_URL)" --colab-url "$(COLAB_URL)" \
	    --repo-url "$(REPO_URL)"; \
	done
	@echo
	@echo "The book is built: $(CURDIR)/_build/html/index.html"
	@echo "Serve it with 'make serve' and open http://127.0.0.1:$(PORT)/ (the 3D scenes need http)."

# The Czech edition's catalogues: the English messages extracted by Sphinx's gettext builder and merged into
# locale/cs/LC_MESSAGES/*.po by sphinx-intl, and the package's own messages (the checkers, the ledger, the
# scenes) into src/quatbook/locale/cs/LC_MESSAGES/<domain>.po; a changed English text becomes a fuzzy entry
# to translate (then `tools/catalogues.py package-compile DOMAIN` writes the package's .mo).
catalogues: $(VENV)/.installed-book assets renderdeps
	$(BIN)/python tools/catalogues.py update
	for domain in exercises proofs scenes; do $(BIN)/python tools/catalogues.py package-update $$domain; done
	$(BIN)/python tools/catalogues.py check || true
	for domain in exercises proofs scenes; do $(BIN)/python tools/catalogues.py package-check $$domain || true; done

# The PDF editions, per language in LANGUAGES: the lecturer's (_build/pdf/quatbook-<lang>.pdf, with the
# solutions) and the student's (quatbook-<lang>-student.pdf). Sphinx's LaTeX builder writes them from the
# HTML build's directory, so from its execution cache (after `make book` nothing is executed again; on a fresh
# clone the first edition's LaTeX build executes the chapters), and latexmk compiles each with XeLaTeX while
# Sphinx writes the next (tools/build_pdfs.py; book/_ext/quatbook_latex.py says why XeLaTeX). Then the site is
# built (from the same execution cache) so that it links the PDFs from the sidebar and holds them in pdf/ (the
# student's site, SOLUTIONS=hide, only the student's). CI= keeps `make book` from starting clean under CI,
# which would delete the PDFs just built.
pdf: $(VENV)/.installed-book assets renderdeps pdfdeps
	$(BIN)/python tools/build_pdfs.py --languages $(LANGUAGES)
	$(MAKE) --no-print-directory book CI=
	@ls -l _build/pdf/*.pdf

test-pdf: $(VENV)/.installed-test pdf
	$(BIN)/python -m pytest -n 2 --dist loadgroup -m pdf tests/pdf

# TeX Live from Debian for the PDF editions: XeLaTeX, latexmk, xindy (the index), Latin Modern and DejaVu,
# the Czech hyphenation; poppler-utils for the PDFs' tests (pdftotext, pdftoppm, pdfimages).
PDF_DEBS := texlive-xetex texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended \
  texlive-lang-czechslovak latexmk xindy fonts-lmodern fonts-dejavu-core poppler-utils
pdfdeps:
	@if ! command -v xelatex >/dev/null 2>&1 || ! command -v latexmk >/dev/null 2>&1 \
	    || ! command -v xindy >/dev/null 2>&1 || ! command -v pdftotext >/dev/null 2>&1 \
	    || ! kpsewhich loadhyph-cs.tex >/dev/null 2>&1; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
	      $(PDF_DEBS) >/dev/null; \
	  else \
	    echo "The PDF editions need TeX Live. Run:  sudo apt-get install -y --no-install-recommends $(PDF_DEBS)"; \
	    exit 1; \
	  fi; \
	fi

# VTK renders the scenes off-screen through EGL with Mesa's software rasteriser.
renderdeps:
	@if ! ldconfig -p | grep -q 'libEGL.so.1 '; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libegl1 libgl1-mesa-dri >/dev/null; \
	  else \
	    echo "The scenes need EGL and Mesa. Run:  sudo apt-get install -y libegl1 libgl1-mesa-dri"; exit 1; \
	  fi; \
	fi

sysdeps:
	@if ! command -v chromium >/dev/null 2>&1; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium fonts-dejavu-core >/dev/null; \
	  else \
	    echo "The browser tests need Debian's chromium. Run:  sudo apt-get install -y chromium fonts-dejavu-core"; exit 1; \
	  fi; \
	fi

# The tests run in two processes (pytest-xdist, one per core); the tests of one page, one fixture build or
# one chapter's scenes stay in one process (--dist loadgroup), so that each is loaded or built once.
# `make test` builds the site through `make pdf` (the PDF editions first, which execute the chapters, then the
# site that links them: each page is executed once per language) and runs every test, the PDFs' (tests/pdf)
# with the others. Under CI it starts from a clean build directory.
test: $(VENV)/.installed-test assets sysdeps pdfdeps
	@if [ -n "$${CI:-}" ]; then echo "CI: clean build (no execution cache)"; rm -rf _build; fi
	$(MAKE) --no-print-directory pdf CI=
	$(BIN)/python -m pytest -n 2 --dist loadgroup

# The edit-test loop: unit, property and doctests, the ledger and the checkers; no book build, no browser.
# Against `make test` it draws 10 hypothesis examples per property instead of 100 (profile "fast", in
# tests/conftest.py), runs a sample of the adversary's cases that meets every checker and every hostile
# answer (-m "not exhaustive"; tests/exercises/test_adversary.py), and leaves to `make test`: the myst-nb
# render (a Sphinx build), JupyterLab, the rendering of every scene, and the ledger's mutation sweeps
# (every wrong edit of every statement, every sampled TeX mutant: about 40 % of the CPU test-fast took).
TEST_FAST_LEAVES = --ignore=tests/proofs/test_render_mystnb.py --ignore=tests/test_lab.py \
  --deselect tests/scenes/test_registry.py::test_write_all_ \
  --deselect tests/proofs/test_notation.py::test_wrong_edits_of_statements_are_rejected \
  --deselect tests/proofs/test_notation.py::test_book_statements_are_the_ledgers_and_wrong_edits_are_rejected \
  --deselect tests/proofs/test_guards.py::test_every_sampled_tex_mutant_is_rejected_by_the_parse_back
test-fast: $(VENV)/.installed-test
	HYPOTHESIS_PROFILE=fast $(BIN)/python -m pytest -n 2 --dist loadgroup \
	  -m "not book and not browser and not site and not exhaustive and not pdf" $(TEST_FAST_LEAVES) tests src/quatbook

serve:
	@test -f _build/html/index.html || { echo "No site yet: run 'make book' first."; exit 1; }
	$(BIN)/python -m http.server $(PORT) --bind 127.0.0.1 --directory _build/html

# The chapters open as notebooks by default (jupytext's "Jupytext Notebook" viewer for .md, set in
# tools/lab/overrides.json), and jupyterlab-myst renders MyST in their Markdown cells.
# Jupyter refuses to start as root without --allow-root (containers and CI run as root).
lab: $(VENV)/.installed-lab
	$(BIN)/jupyter lab --notebook-dir=book --ServerApp.ip=127.0.0.1 --ServerApp.port=$(LAB_PORT) \
	  --LabApp.app_settings_dir="$(CURDIR)/tools/lab" $(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

# A strict mini-site with a single page, for writing a chapter: make page PAGE=rotation
page: $(VENV)/.installed-book assets renderdeps
	$(BIN)/python tools/build_book.py --page $(PAGE) --output /tmp/page-$(PAGE)

# The test lock first: it is the union, and the other locks are constrained to its versions, so that
# every audience gets the same version of a package they share.
lock: | $(VENV)/.uv-$(UV_VERSION)
	$(UV_COMPILE) --extra notebooks --extra practice --group test -o requirements-test.lock
	$(UV_COMPILE) --extra notebooks --extra practice --group book -c requirements-test.lock -o requirements-book.lock
	$(UV_COMPILE) --extra notebooks --extra practice --group lab -c requirements-test.lock -o requirements-lab.lock
	$(UV_COMPILE) --extra practice --group bench -c requirements-test.lock -o requirements-bench.lock

# The benchmarks of the numeric core against the peer libraries (prints ratios; about 2 minutes).
bench: $(VENV)/.installed-bench
	$(BIN)/python benchmarks/bench_numeric.py

clean:
	rm -rf _build book/_static/mathjax book/_static/scenes
