# cog — the two commands: `make demo` (the main job) and `make test` (the suite).
# SAN=address (ASan + UBSan) or SAN=thread (TSan): the same targets in their own build
# folder, build-asan/ or build-tsan/ (docs/sanitizers.md); TSan runs the actors/,
# supervision/ and persistence/ suites.
SAN ?=
empty :=
space := $(empty) $(empty)
ifeq ($(SAN),address)
BUILD ?= build-asan
else ifeq ($(SAN),thread)
BUILD ?= build-tsan
TESTS := actors_core_test actors_test supervision_logic_test supervisor_test supervision_runtime_test \
  persistence_test persistence_crash_test checkpoint_runtime_test
else ifneq ($(SAN),)
$(error SAN must be address or thread, not '$(SAN)')
endif
BUILD ?= build
JOBS ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
# ccache shares objects between checkouts of the tree (paths made relative to it).
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: all deps configure build test bench demo fuzz clean

all: build

deps:
	@scripts/deps.sh

$(BUILD)/build.ninja: | deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOG_SANITIZE=$(SAN) >/dev/null

configure: deps $(BUILD)/build.ninja

# TESTS set (SAN=thread): only those test binaries and what they need.
build: configure
	@cmake --build $(BUILD) -j $(JOBS) $(if $(TESTS),--target $(TESTS))

test: build
	@cd $(BUILD) && $(if $(SAN),$(CURDIR)/scripts/san-env.sh $(SAN)) ctest --output-on-failure -j $(CTEST_JOBS) -LE slow \
	  --timeout 600 $(if $(TESTS),-R '^($(subst $(space),|,$(strip $(TESTS))))$$')

# deps-bench.sh adds ROS 1 (net_roundtrip_bench's baseline); cmake again to find it.
bench: configure
	@scripts/deps-bench.sh
	@cmake $(BUILD) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	@cmake --build $(BUILD) --target benches -j $(JOBS)
	@scripts/bench.sh $(BUILD)

# libFuzzer targets (fuzz/, docs/fuzzing.md) in their own clang tree; FUZZ_RUNS inputs each,
# figures in build/fuzz/summary.json; FUZZ_SECONDS caps each target's time (scripts/fuzz.sh).
FUZZ_RUNS ?= 1000000
FUZZ_BUILD ?= build-fuzz
fuzz: deps
	@scripts/deps-fuzz.sh
	@[ -f $(FUZZ_BUILD)/build.ninja ] || CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release -DCOG_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzzers
	@scripts/fuzz.sh $(FUZZ_BUILD) build/fuzz $(FUZZ_RUNS) $(FUZZ_TARGETS)

demo: build
	@$(BUILD)/bin/cog demo

clean:
	rm -rf $(BUILD)
