# vision_tracking: the two commands are `make demo` and `make test`.
# Each target does whatever set-up it still needs (Debian packages, venv, catkin build).
SHELL := /bin/bash
OUTPUT_DIR ?= $(CURDIR)/output/demo

.PHONY: all setup build demo test unit lint install bench clean

all: build

setup:
	tools/setup.sh apt venv

build:
	tools/setup.sh apt venv build

demo: build
	tools/demo.sh "$(OUTPUT_DIR)"

test: build
	tools/setup.sh test-deps
	tools/run_tests.sh

lint: build
	tools/setup.sh test-deps
	tools/lint.sh

# a catkin install space: make install PREFIX=DIR, then source DIR/setup.bash
install:
	tools/setup.sh apt venv
	PREFIX="$(PREFIX)" tools/setup.sh install

unit: build
	./env.sh python -m pytest -q test/unit

bench: build
	tools/setup.sh bench-deps
	./env.sh python bench/bench.py

clean:
	rm -rf .build
