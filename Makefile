# cog — the two commands: `make demo` (the main job) and `make test` (the suite).
BUILD ?= build
JOBS ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
# ccache shares objects between checkouts of the tree (paths made relative to it).
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: all deps configure build test bench demo clean

all: build

deps:
	@scripts/deps.sh

$(BUILD)/build.ninja: | deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null

configure: deps $(BUILD)/build.ninja

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(CTEST_JOBS) --timeout 600

# deps-bench.sh adds ROS 1 (net_roundtrip_bench's baseline); cmake again to find it.
bench: configure
	@scripts/deps-bench.sh
	@cmake $(BUILD) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	@cmake --build $(BUILD) --target benches -j $(JOBS)
	@scripts/bench.sh $(BUILD)

demo: build
	@$(BUILD)/bin/cog demo

clean:
	rm -rf $(BUILD)
