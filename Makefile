# vision_tracking: the two commands are `make demo` and `make test`.
# Each target does whatever set-up it still needs (Debian packages, venv, catkin build).
SHELL := /bin/bash
OUTPUT_DIR ?= $(CURDIR)/output/demo

.PHONY: all setup build demo test unit lint install bench profile soak faults faults-doc sweep envelope-doc realism-doc loaded uncapped topics topics-doc mutants test-doc clean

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

# the mutation check, every mutant (test/mutants.yaml; the fast tier also runs in make test):
# the table goes to doc/testing.md
mutants: build
	tools/setup.sh test-deps
	./env.sh python tools/mutants.py --tier all --doc doc/testing.md

# the counts of the last make test (output/tests.md) into doc/testing.md
test-doc:
	python3 tools/doc_block.py doc/testing.md tests output/tests.md

unit: build
	./env.sh python -m pytest -q test/unit

bench: build
	tools/setup.sh bench-deps
	./env.sh python bench/bench.py

# py-spy on the nodes of a live demo: the top functions of each (tools/profile.sh)
profile: build
	tools/setup.sh bench-deps
	tools/profile.sh

# the live demo for 30 simulated minutes: memory of every node, evaluation cost, error per lap;
# CHAOS=1 [SEED=n]: a random node of the pipeline killed every 2-3 simulated minutes
soak: build
	tools/setup.sh bench-deps
	./env.sh python bench/soak.py $(if $(SIM_MINUTES),--sim-minutes $(SIM_MINUTES)) $(if $(CHAOS),--chaos --seed $(or $(SEED),0) --out output/soak_chaos --clean output/soak/soak.json)

# every node-death rostest with KILLS kills (default 10) at random moments (SEED): the
# table of holds and recoveries in output/faults/faults.md
faults: build
	KILLS=$(or $(KILLS),10) SEED=$(or $(SEED),0) tools/faults.sh

# that table into doc/faults.md (FAULTS=DIR: an earlier make faults' output, else one now)
faults-doc: build
	$(if $(FAULTS),,$(MAKE) faults)
	python3 tools/doc_block.py doc/faults.md faults $(or $(FAULTS),output/faults)/faults.md

# a sweep of demo.launch over a grid: make sweep SPEC=config/sweeps/smoke.yaml OUT=output/sweep
SPEC ?= config/sweeps/smoke.yaml
# $(call own_spec,DEFAULT): SPEC when the user gave one, else a target's own DEFAULT (not
# make sweep's smoke.yaml above: make loaded and make uncapped ran the smoke spec)
own_spec = $(if $(filter file,$(origin SPEC)),$(1),$(SPEC))
OUT ?= $(CURDIR)/output/sweep
sweep: build
	tools/setup.sh sweep-deps
	./env.sh rosrun vision_tracking sweep "$(SPEC)" --out "$(OUT)" $(if $(WORKERS),--workers $(WORKERS)) $(if $(SCHEDULER),--scheduler $(SCHEDULER))

# the envelope into doc/sweeps.md (its summary.md) and its two figures: a sweep of
# config/sweeps/envelope.yaml (about 35 min on 2 cores), or an existing one: ENVELOPE=DIR
ENVELOPE ?=
envelope-doc: build
	$(if $(ENVELOPE),,$(MAKE) sweep SPEC=config/sweeps/envelope.yaml OUT=$(CURDIR)/output/envelope)
	cp $(or $(ENVELOPE),output/envelope)/tracking_vs_speed.png doc/envelope_tracking_vs_speed.png
	cp $(or $(ENVELOPE),output/envelope)/success_map.png doc/envelope_success_map.png
	sed '1,2d' $(or $(ENVELOPE),output/envelope)/summary.md > $(or $(ENVELOPE),output/envelope)/summary_doc.md
	python3 tools/doc_block.py doc/sweeps.md envelope $(or $(ENVELOPE),output/envelope)/summary_doc.md

# the unkind testbed's envelope (#36) and the tracker's ablation (#37) into doc/realism.md
# (the realism sweep's summary.md, the ablation table, the harder targets' summary.md) and
# two figures: sweeps of config/sweeps/realism.yaml, ablation.yaml and harder_targets.yaml
# (about 50, 20 and 8 min on 2 cores), or existing ones: REALISM=DIR ABLATION=DIR HARDER=DIR
REALISM ?=
ABLATION ?=
HARDER ?=
realism-doc: build
	$(if $(REALISM),,$(MAKE) sweep SPEC=config/sweeps/realism.yaml OUT=$(CURDIR)/output/realism)
	$(if $(ABLATION),,$(MAKE) sweep SPEC=config/sweeps/ablation.yaml OUT=$(CURDIR)/output/ablation)
	cp $(or $(REALISM),output/realism)/cases.png doc/realism_cases.png
	cp $(or $(REALISM),output/realism)/success_map.png doc/realism_success_map.png
	sed '1,2d' $(or $(REALISM),output/realism)/summary.md > $(or $(REALISM),output/realism)/summary_doc.md
	python3 tools/doc_block.py doc/realism.md realism $(or $(REALISM),output/realism)/summary_doc.md
	./env.sh python tools/ablation_table.py $(or $(REALISM),output/realism) $(or $(ABLATION),output/ablation) --out $(or $(ABLATION),output/ablation)/ablation.md
	python3 tools/doc_block.py doc/realism.md ablation $(or $(ABLATION),output/ablation)/ablation.md
	$(if $(HARDER),,$(MAKE) sweep SPEC=config/sweeps/harder_targets.yaml OUT=$(CURDIR)/output/harder_targets)
	sed '1,2d' $(or $(HARDER),output/harder_targets)/summary.md > $(or $(HARDER),output/harder_targets)/summary_doc.md
	python3 tools/doc_block.py doc/realism.md harder $(or $(HARDER),output/harder_targets)/summary_doc.md

# who receives what at which rate in a running demo (ARGS: its args, e.g. mode:=live):
# output/topics.md (tools/topic_rates.py, #39)
topics: build
	mkdir -p output
	./env.sh python tools/topic_rates.py --out $(CURDIR)/output/topics.md $(ARGS)

# the live demo's table of it into doc/benchmarks.md
topics-doc: build
	mkdir -p output
	./env.sh python tools/topic_rates.py --out $(CURDIR)/output/topics_live.md mode:=live
	sed '1,2d' output/topics_live.md > output/topics_live_doc.md
	python3 tools/doc_block.py doc/benchmarks.md topics output/topics_live_doc.md

# a sweep (SPEC, default config/sweeps/envelope.yaml) capped at real time, then uncapped,
# on the same workers: output/uncapped/uncapped.md; exit 1 if a cell's success differs,
# the tracking median moves more than 5 % or uncapped is not 2x the cells per hour (#39)
uncapped: build
	tools/setup.sh sweep-deps
	./env.sh python tools/uncapped.py $(call own_spec,config/sweeps/envelope.yaml) --out $(CURDIR)/output/uncapped $(if $(WORKERS),--workers $(WORKERS))

# the same runs (SPEC, default config/sweeps/loaded.yaml: the sensors' links on; or
# config/sweeps/loaded_demo.yaml: the demo as it ships, #39) idle and beside
# CPU-bound processes (LOAD, default the cores): output/loaded/loaded.md; exit 1 if unequal
loaded: build
	./env.sh python tools/loaded.py $(call own_spec,config/sweeps/loaded.yaml) --out $(CURDIR)/output/loaded $(if $(LOAD),--load $(LOAD))

clean:
	rm -rf .build
