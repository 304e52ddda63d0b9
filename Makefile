# The two commands a new user needs on a fresh Debian 12 machine:
#   make demo   installs, builds, runs the main job and writes its results
#   make test   installs, builds, runs every test
BUILD_DIR ?= build
JOBS      ?= 2
TRISPACE  := $(BUILD_DIR)/apps/trispace/trispace

.PHONY: all deps build demo test bench clean

all: build

deps:
	@scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

DEMO_DIR  ?= results/demo

# The main job: the BMArm star of the paper (Table I row 3) learned over repetitions, with plots
# and the 3D replay of the runs before and after learning.
demo: build
	$(TRISPACE) learn experiments/bmarm_star_row3.yaml -o $(DEMO_DIR)
	$(TRISPACE) plot $(DEMO_DIR)
	$(TRISPACE) view $(DEMO_DIR)
	@echo "demo: results and figures in $(DEMO_DIR)/; open $(DEMO_DIR)/replay.html in a browser"

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD_DIR)/bench/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD_DIR)
