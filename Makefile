# The two commands a new user needs on a fresh Debian 12 machine:
#   make demo   installs, builds, runs the main job and writes its results
#   make test   installs, builds, runs every test
BUILD_DIR ?= build
JOBS      ?= 2
TRISPACE  := $(BUILD_DIR)/apps/trispace/trispace

.PHONY: all deps build demo test test-sanitize fuzz bench clean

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

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer, in its own build directory,
# at -O1 (half the compile time of -O3 with the sanitizers; .ci/run runs it after make test).
# LeakSanitizer ignores what Open MPI keeps from MPI_Init (tests/sanitize/lsan.supp).
# Without the Python module: its tests load it into Debian's uninstrumented python3, where the
# ASan runtime cannot come first (docs/reliability.md). SANITIZE_CTEST_ARGS selects tests, e.g.
# SANITIZE_CTEST_ARGS="-E '^(integration|ros|viewer)\.'".
SANITIZE_DIR   ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DTRISPACE_BUILD_BENCH=OFF -DTRISPACE_WITH_PYTHON=OFF \
	  "-DCMAKE_CXX_FLAGS=$(SANITIZE_FLAGS)" "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp \
	  ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS) $(SANITIZE_CTEST_ARGS)

# libFuzzer on the readers (tests/fuzz), built with clang in its own directory: FUZZ_SECONDS per
# harness, one harness at a time (FUZZ_ONLY=fuzz_model_yaml runs one).
FUZZ_DIR     ?= build-fuzz
FUZZ_SECONDS ?= 180
FUZZ_FLAGS   := -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Fuzz -DTRISPACE_FUZZ=ON \
	  -DTRISPACE_BUILD_TESTS=OFF -DTRISPACE_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS=$(FUZZ_FLAGS)"
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzzers
	FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz.sh $(FUZZ_DIR)

bench: build
	@for b in $(BUILD_DIR)/bench/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
