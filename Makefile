# Three commands do all set-up on a fresh machine: `make repro`, `make test` and
# `make paper-results` (the stored thesis-scale results, restored, and their paper).
# Each creates .venv on first use and installs the project into it (editable, dev extras).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

# The paper stage needs LaTeX (latexmk, pdflatex, the packages below) and the tests read the
# PDF with pdftotext; on Debian as root they are installed here, elsewhere a note says what to
# install (the paper stage then stops with the same instructions).
TEX_PACKAGES := latexmk texlive-latex-recommended texlive-fonts-recommended \
	poppler-utils

.PHONY: test repro paper-results bench lint clean-venv tex lock

$(STAMP): pyproject.toml constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	# torch first, pinned: the CPU wheel on local disk, never a CUDA build.
	$(PY) -m pip install -q -c constraints.txt torch==2.13.0
	$(PY) -m pip install -q -c constraints.txt -e '.[dev]'
	touch $(STAMP)

tex:
	@if command -v latexmk >/dev/null && command -v pdftotext >/dev/null; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	  echo "installing LaTeX: apt-get install $(TEX_PACKAGES)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends $(TEX_PACKAGES) >/dev/null; \
	else \
	  echo "note: latexmk/pdftotext not found; the paper needs: apt-get install $(TEX_PACKAGES)"; \
	fi

# Two pytest processes, each test file kept on one (a file's module fixtures, such as the smoke
# run of the pipeline tests, are built once); the smoke-run file alone is most of the time.
test: $(STAMP) tex
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(PY) -m pytest -n 2 --dist loadfile

repro: $(STAMP) tex
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(VENV)/bin/neatcomp repro

# The paper profile's stored results (store/, see README) put into this workspace and the
# paper built from them; never runs a NEAT or WVF stage (it names what is not stored).
paper-results: $(STAMP) tex
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(VENV)/bin/neatcomp store restore paper --build

bench: $(STAMP)
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(PY) -m benchmarks

lint: $(STAMP)
	$(VENV)/bin/ruff check neatcomp stages tests benchmarks scripts

clean-venv:
	rm -rf $(VENV)

# Re-resolve pyproject.toml in a clean virtual environment and write every version it got
# (transitive ones too) to constraints.txt, which every install above is held to.
LOCK_VENV := .lock-venv
lock:
	rm -rf $(LOCK_VENV) && $(PYTHON) -m venv $(LOCK_VENV)
	$(LOCK_VENV)/bin/pip install -q --upgrade pip
	$(LOCK_VENV)/bin/pip install -q torch==2.13.0
	$(LOCK_VENV)/bin/pip install -q -e '.[dev]'
	{ sed -n '/^#/p' constraints.txt; echo 'torch==2.13.0'; \
	  $(LOCK_VENV)/bin/pip freeze --exclude-editable | grep -v '^torch=='; } > constraints.txt.new
	mv constraints.txt.new constraints.txt
	rm -rf $(LOCK_VENV)
