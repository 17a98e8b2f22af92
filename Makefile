# keyframe: the two commands are `make render` and `make test` (see README.md).
# The Makefile drives CMake/CTest in $(BUILD) and installs what they need on Debian.

BUILD   ?= build
PREFIX  ?= /usr/local
KEYS    ?= examples/fly-by.key
NAME    := $(basename $(notdir $(KEYS)))
OUT     ?= out/$(NAME)
WIDTH   ?= 640
HEIGHT  ?= 480
FPS     ?= 30
KFLAGS  ?=
CORES   := $(shell nproc 2>/dev/null || echo 2)
# POV-Ray spends most of a small frame's wall time waiting, not computing: measured
# on 2 cores (docs/benchmarks.md), 4 jobs a core keep both cores busy, 1 a core
# leaves half the machine idle.
JOBS    ?= $(shell echo $$(( $(CORES) * 4 )))
CTEST_JOBS ?= $(shell echo $$(( $(CORES) * 2 )))

MAKEFLAGS += --no-print-directory

KEYFRAME := $(BUILD)/keyframe
ENSURE   := tools/ensure-packages

.PHONY: all build test render golden install clean distclean deps-build deps-test deps-render

all: build

deps-build:
	@$(ENSURE) build
deps-test:
	@$(ENSURE) test
deps-render:
	@$(ENSURE) render

# CMake decides what to rebuild; this target always asks it.
build: deps-build
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON >/dev/null
	@cmake --build $(BUILD) -j $(CORES)

test: deps-test build
	@cd $(BUILD) && ctest --output-on-failure -j $(CTEST_JOBS)

render: deps-render build
	@$(KEYFRAME) --fps $(FPS) --width $(WIDTH) --height $(HEIGHT) $(KFLAGS) "$(KEYS)" "$(OUT)/$(NAME)_"
	@tools/render-frames "$(OUT)" "$(NAME)_" $(WIDTH) $(HEIGHT) $(JOBS)

# Regenerates tests/golden/ from the examples: only on purpose, then read the diff.
golden: build
	@cmake --build $(BUILD) --target golden

install: build
	@cmake --install $(BUILD) --prefix "$(PREFIX)"

clean:
	rm -rf $(BUILD)

distclean: clean
	rm -rf out
