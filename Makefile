# vision_tracking: the two commands are `make demo` and `make test`.
# Each target does whatever set-up it still needs (Debian packages, venv, catkin build).
SHELL := /bin/bash
OUTPUT_DIR ?= $(CURDIR)/output/demo

.PHONY: all setup build demo test unit rostest bench clean

all: build

setup:
	tools/setup.sh apt venv

build:
	tools/setup.sh apt venv build

demo: build
	tools/demo.sh "$(OUTPUT_DIR)"

test: build
	tools/run_tests.sh

unit: build
	./env.sh python -m pytest -q test/unit

bench: build
	tools/setup.sh bench-deps
	./env.sh python bench/bench.py

clean:
	rm -rf .build
