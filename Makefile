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
# Motion blur (docs/motion-blur.md): MOTION_BLUR sub-frames a frame, averaged in linear
# light, over a shutter open SHUTTER of the frame interval; 1 is none. make preview
# leaves it out unless PREVIEW_MOTION_BLUR=yes.
MOTION_BLUR ?= 1
SHUTTER ?= 0.5
PREVIEW_MOTION_BLUR ?= no
ifneq ($(filter --motion-blur% --shutter%,$(KFLAGS)),)
  $(error give the motion blur as MOTION_BLUR=N SHUTTER=S rather than in KFLAGS (make preview leaves it out unless PREVIEW_MOTION_BLUR=yes))
endif
ifeq ($(filter yes no,$(PREVIEW_MOTION_BLUR)),)
  $(error PREVIEW_MOTION_BLUR must be yes or no, not '$(PREVIEW_MOTION_BLUR)')
endif
# blur_flags N: keyframe's options for N sub-frames (none for 1).
blur_flags = $(if $(filter-out 1,$(1)),--motion-blur $(1) --shutter $(SHUTTER))
CORES   := $(shell nproc 2>/dev/null || echo 2)
# POV-Ray spends most of a small frame's wall time waiting, not computing: measured
# on 2 cores (docs/rendering.md), 4 processes a core, each over a chunk of frames,
# keep both cores busy; 1 a core leaves half the machine idle.
JOBS    ?= $(shell echo $$(( $(CORES) * 4 )))
SCHEDULER ?= local
ifeq ($(filter $(SCHEDULER),local slurm),)
  $(error SCHEDULER must be local or slurm, not '$(SCHEDULER)')
endif
SLURM_TASKS ?= 32
SLURM_ARGS ?=
# POV-Ray's settings (the chunks' KF_QUALITY and KF_SUBFRAME_QUALITY): QUALITY for
# make render's frames, SUBFRAME_QUALITY for each sub-frame of a blurred one,
# PREVIEW_QUALITY for make preview's drafts. Their defaults are in
# tools/keyframe_render/quality.py, chosen by quality per CPU second (tools/bench-quality,
# docs/benchmarks.md): its NAME = "..." line read as it is, as the viewer's build reads
# it (a Python start would cost make render with nothing to do 40 ms a setting).
quality_default = $(shell sed -n 's/^$(1) = "\(.*\)"$$/\1/p' tools/keyframe_render/quality.py)
QUALITY ?= $(or $(KF_QUALITY),$(call quality_default,QUALITY))
SUBFRAME_QUALITY ?= $(or $(KF_SUBFRAME_QUALITY),$(call quality_default,SUBFRAME_QUALITY))
PREVIEW_QUALITY ?= $(call quality_default,PREVIEW_QUALITY)
PREVIEW_WIDTH  := $(shell echo $$(( $(WIDTH) / 2 > 0 ? $(WIDTH) / 2 : 1 )))
PREVIEW_HEIGHT := $(shell echo $$(( $(HEIGHT) / 2 > 0 ? $(HEIGHT) / 2 : 1 )))
CTEST_JOBS ?= $(shell echo $$(( $(CORES) * 2 )))
# More ctest options for `make test` and `make sanitize`, e.g. CTEST_ARGS="-L unit".
CTEST_ARGS ?=

MAKEFLAGS += --no-print-directory

KEYFRAME := $(BUILD)/keyframe
# A check that found every package is remembered until dpkg next installs or removes
# something (tools/ensure-packages --stamps).
PACKAGE_STAMPS := $(BUILD)/package-checks
ENSURE   := tools/ensure-packages --stamps $(PACKAGE_STAMPS)

SANITIZE_BUILD ?= build-sanitize
# Every report is fatal, leaks too, with an exit status no test expects (a test that
# expects status 1 for bad input must not pass on a sanitizer's default 1).
# The window libraries' own lasting allocations are not reported (tests/lsan-suppressions.txt).
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:exitcode=86 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=87 \
                LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan-suppressions.txt:print_suppressions=0

BENCH_BUILD  ?= build-bench
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_JOBS    ?= $(CORES)

.PHONY: all build build-view build-tests test sanitize fuzz bench lint scenes render video gif preview sheet plots golden \
        view install fresh-check clean distclean deps-build deps-test deps-render deps-view deps-video deps-preview \
        deps-sheet deps-plots deps-golden deps-fuzz deps-bench deps-lint deps-fresh-check

all: build

# Each target installs the packages it uses and no others (tools/ensure-packages):
# the program's build, POV-Ray for make render, ImageMagick only when it averages
# sub-frames (MOTION_BLUR above 1), ffmpeg for the videos; the test packages only for
# make test.
blur_group = $(if $(filter-out 1,$(1)),blur)
PREVIEW_BLUR := $(if $(filter yes,$(PREVIEW_MOTION_BLUR)),$(MOTION_BLUR),1)
# checked GROUP...: the stamp ensure-packages leaves for GROUP... . Make compares it with
# dpkg's status file and the script itself, and runs the check only when one of them
# is newer: a make render with nothing to do starts no process for its packages. (No
# status file, no dpkg: the check runs every time, looking for the commands.)
DPKG_STATUS := $(wildcard $(or $(DPKG_ADMINDIR),/var/lib/dpkg)/status)
empty :=
checked = $(PACKAGE_STAMPS)/packages-$(subst $(empty) $(empty),+,$(strip $(1)))
$(PACKAGE_STAMPS)/packages-%: $(DPKG_STATUS) tools/ensure-packages
	@$(ENSURE) $(subst +, ,$*)
deps-build: $(call checked,build)
# The test packages depend on the node and npm found (ensure-packages compares its list).
deps-test:
	@$(ENSURE) test
deps-render: $(call checked,render $(call blur_group,$(MOTION_BLUR)))
deps-view: $(call checked,view)
deps-video: $(call checked,video $(call blur_group,$(MOTION_BLUR)))
deps-preview: $(call checked,video $(call blur_group,$(PREVIEW_BLUR)))
deps-sheet: $(call checked,sheet $(call blur_group,$(MOTION_BLUR)))
deps-plots: $(call checked,plots)
deps-fuzz: $(call checked,fuzz)
deps-bench: $(call checked,bench)
deps-lint: $(call checked,lint)
deps-golden: $(call checked,golden)
deps-fresh-check: $(call checked,fresh-check)

# A new build folder gets Ninja where it is installed (or CMAKE_GENERATOR from the
# environment): its build with nothing to do takes milliseconds where CMake's Makefiles
# take most of a second. A folder keeps the generator it was made with.
new_generator = $${CMAKE_GENERATOR:-$$(command -v ninja >/dev/null && echo Ninja || echo 'Unix Makefiles')}
# configure DIR ON|OFF: CMake's configure of DIR with the tests (ON) or without, run only
# when DIR has no cache, when its cache holds other options, or when its last configure
# failed (the cache is then newer than the build files). Otherwise there is nothing to
# configure: CMake reruns it itself, at build time, when a CMakeLists.txt changes.
configure = cache=$(1)/CMakeCache.txt; \
  { [ $(1)/build.ninja -nt $$cache ] || [ $(1)/Makefile -nt $$cache ]; } && \
  [ "$$(grep -cxF -e 'BUILD_TESTING:BOOL=$(2)' -e 'CMAKE_BUILD_TYPE:STRING=Release' $$cache 2>/dev/null)" = 2 ] || \
  CMAKE_GENERATOR="$(new_generator)" cmake -S . -B $(1) -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=$(2) >/dev/null
# build_program DIR [TARGETS]: the keyframe target alone (or TARGETS); in a Ninja folder
# by ninja itself, which is all cmake --build would run, without CMake's own start (a
# tenth of a second).
build_program = if [ -f $(1)/build.ninja ]; then cd $(1) && ninja -j $(CORES) $(or $(2),keyframe); \
  else cmake --build $(1) -j $(CORES) --target $(or $(2),keyframe); fi

# The program alone: the tests are neither configured nor built, so make render needs
# none of their packages. CMake decides what to rebuild; this target always asks it, for
# the program only. make test configures the same folder with the tests, and make
# render after it without them (so that ctest there finds no tests rather than run
# ones not rebuilt since): each switch is one configure (a quarter to half a second)
# and rebuilds nothing, where a folder each would compile the program twice.
build: deps-build
	@$(call configure,$(BUILD),OFF)
	@$(call build_program,$(BUILD))
# The program and its viewer, keyframe-view. A folder configured before the viewer's
# packages were installed has no viewer target: CMake looks for them again.
build-view: deps-view
	@$(call configure,$(BUILD),OFF)
	@grep -qs 'keyframe-view' $(BUILD)/build.ninja $(BUILD)/Makefile || cmake -S . -B $(BUILD) -DKEYFRAME_VIEWER=ON >/dev/null
	@$(call build_program,$(BUILD),keyframe keyframe-view)
# The program and every test.
build-tests: deps-test
	@$(call configure,$(BUILD),ON)
	@cmake --build $(BUILD) -j $(CORES)

# A skipped test fails the run under CI=true, and where make could have installed what
# it needed; elsewhere the closing line counts the skips (tools/run-tests).
# The Khronos glTF validator (npm, pinned in tests/gltf/package-lock.json) goes into
# the build tree, where the tests look for it; installed again only when the lock changes.
test: deps-test build-tests
	@tools/ensure-gltf-validator tests/gltf $(BUILD)/gltf-validator
	@tools/run-tests $(BUILD) $(CTEST_JOBS) -- $(CTEST_ARGS)

# The whole test suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps-test
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON -DKEYFRAME_SANITIZE=ON >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(CORES)
	@tools/ensure-gltf-validator tests/gltf $(SANITIZE_BUILD)/gltf-validator
	@tools/run-tests $(SANITIZE_BUILD) $(CTEST_JOBS) $(SANITIZE_ENV) -- $(CTEST_ARGS)

# libFuzzer over parsing and validation for FUZZ_SECONDS, on FUZZ_JOBS cores; a crash
# lands in tests/fuzz-regressions/ (commit it with the fix), which ctest replays.
fuzz: deps-fuzz
	@cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF -DKEYFRAME_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(CORES) --target keyframe_fuzz
	@tools/run-fuzzer $(FUZZ_BUILD)/keyframe_fuzz $(FUZZ_BUILD)/corpus $(FUZZ_SECONDS) $(FUZZ_JOBS)

# Every figure of docs/benchmarks.md, each beside its baseline in the same run.
bench: deps-bench
	@cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DKEYFRAME_BENCH=ON >/dev/null
	@cmake --build $(BENCH_BUILD) -j $(CORES)
	@tools/bench $(BENCH_BUILD)

# shellcheck on every shell script, clang-format (.clang-format) on every C++ file git
# tracks; .ci/run runs it first.
lint: deps-lint
	@tools/lint

# SCHEDULER=local: JOBS POV-Ray processes here, each over a chunk of frames.
# SCHEDULER=slurm: a Slurm job array of at most SLURM_TASKS tasks, SLURM_ARGS given to
# sbatch; OUT must be on a file system the nodes share (docs/rendering.md).
# render_frames DIR WIDTH HEIGHT: the PNGs of DIR/$(NAME)_NNNN.pov, by SCHEDULER.
ifeq ($(SCHEDULER),slurm)
render_frames = tools/render-slurm "$(1)" "$(NAME)_" $(2) $(3) $(SLURM_TASKS) $(SLURM_ARGS)
else
render_frames = tools/render-frames "$(1)" "$(NAME)_" $(2) $(3) $(JOBS)
endif
# The scenes, and beside them the pose and key tables that plots and sheet read, and
# the whole animation as a glTF asset for 3D viewers and Blender (docs/gltf.md).
POSES := $(OUT)/$(NAME)-poses.csv
KEYTABLE := $(OUT)/$(NAME)-keys.csv
GLTF := $(OUT)/$(NAME).glb
# A key a frame in every channel, so that Blender 3.4, which blends glTF's rotations
# by nlerp and drops cubic tangents, shows the frames too (docs/gltf-blender.md);
# GLTF_FLAGS= keeps the exact curves where glTF can hold them.
GLTF_FLAGS ?= --gltf-bake
scenes: deps-build build
	@$(KEYFRAME) --fps $(FPS) --width $(WIDTH) --height $(HEIGHT) $(KFLAGS) $(call blur_flags,$(MOTION_BLUR)) \
	  --poses "$(POSES)" --keys "$(KEYTABLE)" --gltf "$(GLTF)" $(GLTF_FLAGS) "$(KEYS)" "$(OUT)/$(NAME)_"
render: deps-render scenes
	@KF_QUALITY="$(QUALITY)" KF_SUBFRAME_QUALITY="$(SUBFRAME_QUALITY)" $(call render_frames,$(OUT),$(WIDTH),$(HEIGHT))

# The animation in a window, playing in real time, reloaded whenever KEYS (or a file
# KFLAGS names) is saved; H there lists the keys (docs/viewer.md).
view: deps-view build-view
	@$(KEYFRAME) --fps $(FPS) --width $(WIDTH) --height $(HEIGHT) $(KFLAGS) "$(KEYS)"

# The motion from the tables, with gnuplot: no render needed (docs/viewing.md).
plots: deps-plots scenes
	@tools/plot-motion "$(POSES)" "$(KEYTABLE)" "$(OUT)/$(NAME)-motion" "$(KEYS)$(if $(KFLAGS), $(KFLAGS))"

# The rendered frames as one file, encoded again only when a frame or a setting
# changed (docs/viewing.md).
video: deps-video render
	@tools/encode mp4 "$(OUT)" "$(NAME)_" "$(OUT)/$(NAME).mp4" $(FPS)
gif: deps-video render
	@tools/encode gif "$(OUT)" "$(NAME)_" "$(OUT)/$(NAME).gif" $(FPS)

# A draft in its own folder, OUT/preview/: half the size, no antialiasing, quick
# quality, no motion blur (unless PREVIEW_MOTION_BLUR=yes); the frames of make render
# are not touched.
preview: deps-preview build
	@$(KEYFRAME) --fps $(FPS) --width $(PREVIEW_WIDTH) --height $(PREVIEW_HEIGHT) $(KFLAGS) \
	  $(call blur_flags,$(PREVIEW_BLUR)) "$(KEYS)" "$(OUT)/preview/$(NAME)_"
	@KF_QUALITY="$(PREVIEW_QUALITY)" KF_SUBFRAME_QUALITY="$(SUBFRAME_QUALITY)" $(call render_frames,$(OUT)/preview,$(PREVIEW_WIDTH),$(PREVIEW_HEIGHT))
	@tools/encode gif "$(OUT)/preview" "$(NAME)_" "$(OUT)/$(NAME)-preview.gif" $(FPS)

# 12 frames on one page, keys first, each with its frame number and time.
sheet: deps-sheet render
	@tools/sheet "$(OUT)" "$(NAME)_" "$(KEYTABLE)" "$(POSES)" "$(OUT)/$(NAME)-sheet.png"

# Regenerates tests/golden/ from the examples: only on purpose, then read the diff.
golden: deps-golden
	@$(call configure,$(BUILD),ON)
	@cmake --build $(BUILD) -j $(CORES) --target golden

# The README's two commands on a new machine: a minimal Debian 12 made by debootstrap,
# the project cloned into it, make render, then make test (root; about a quarter of an
# hour and 6 GB of disk; not part of make test, it downloads a system; docs/testing.md).
fresh-check: deps-fresh-check
	@tools/fresh-check

install: build
	@cmake --install $(BUILD) --prefix "$(PREFIX)"

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) $(BENCH_BUILD)

distclean: clean
	rm -rf out
