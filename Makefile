# make demo : install missing Debian packages, configure, build, render scenes/lighting_showcase.x3d
# make test : the same set-up, then every test (ctest), then the Python package's (test-python)
# make test-python : the Python package built by pip in a fresh venv over this build, and its pytest suite
# make report : the conformance cases side by side with their references, in build/report/index.html
# make test-asan : every test again, built with AddressSanitizer + UBSan (in build-asan)
# make test-tsan : the tests without a device again, built with ThreadSanitizer (in build-tsan)
# make fuzz : the libFuzzer target over parse/animate/flatten for FUZZ_SECONDS (needs clang),
#             then over the ClassicVRML, JSON and glTF front ends for FUZZ_FRONT_END_SECONDS each
# make bench : vkx3d, view3dscene and the floor side by side on the issue-8 cases (not in CI)
# make bench-scaling : vkx3d's end-to-end time against triangle count and resolution
BUILD    ?= build
JOBS     ?= $(shell nproc)
PACKAGES := cmake ninja-build g++ make pkg-config \
            mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers glslang-tools spirv-tools \
            libglm-dev libglfw3-dev libtinyxml2-dev libstb-dev libgtest-dev zlib1g-dev xvfb xauth xdotool \
            liblcms2-dev libfreetype-dev fonts-dejavu-core fonts-dejavu-extra nlohmann-json3-dev libtinygltf-dev libdraco-dev libmeshoptimizer-dev duktape-dev \
            python3-dev python3-venv

ASAN_BUILD   ?= build-asan
TSAN_BUILD   ?= build-tsan
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 120
FUZZ_FRONT_END_SECONDS ?= 60
# LeakSanitizer: suppressions for third-party libraries only (Mesa, the Vulkan loader, LLVM).
SAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0 \
           LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
           UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# The floor (../shared/tools/floor): bare Vulkan, one mesh, stb PNG; what bench compares with.
FLOOR_SRC := $(CURDIR)/../shared/tools/floor
BENCH_ARGS ?=

.PHONY: all deps deps-fuzz configure build demo test test-python report test-asan test-tsan fuzz clean bench bench-scaling floor

all: build

# Installs only what is missing, so a machine that has everything never calls apt.
deps:
	@missing=$$(for p in $(PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:" $$missing; \
	  if [ "$$(id -u)" -ne 0 ]; then \
	    echo "error: not root; run: sudo apt-get install -y" $$missing >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

$(BUILD)/build.ninja: CMakeLists.txt tests/CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The demo needs the renderer only; the tests are built by `make test`.
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target vkx3d
	@mkdir -p out
	./$(BUILD)/vkx3d --offscreen scenes/lighting_showcase.x3d out/lighting_showcase.png
	@echo "wrote out/lighting_showcase.png"

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	@$(MAKE) --no-print-directory test-python

# Debian's Python (the one python3-dev has headers for). numpy, pytest and the build's
# scikit-build-core and nanobind come from PyPI. The package links this build's libvkx3d
# (vkx3d_DIR), so pip compiles the binding only; python/CMakeLists.txt builds the library
# itself when pip is run without it.
PYTHON  ?= /usr/bin/python3
PY_VENV := $(BUILD)/python-venv
test-python: build
	rm -rf $(PY_VENV)
	$(PYTHON) -m venv $(PY_VENV)
	$(PY_VENV)/bin/pip install -q --disable-pip-version-check numpy pytest
	$(PY_VENV)/bin/pip install -q --disable-pip-version-check . \
	  --config-settings=cmake.define.vkx3d_DIR=$(CURDIR)/$(BUILD) \
	  --config-settings=build-dir=$(CURDIR)/$(BUILD)/python-build
	cd tests/python && VKX3D_BINARY=$(CURDIR)/$(BUILD)/vkx3d $(CURDIR)/$(PY_VENV)/bin/python -m pytest -q -p no:cacheprovider

# Runs the conformance test with VKX3D_REPORT_DIR set, then tests/make_report.py (the CMake
# target `report`); failing cases are in the report, not a failed make.
report: configure
	cmake --build $(BUILD) -j $(JOBS) --target report
	@echo "open $(BUILD)/report/index.html"

# The sanitizer builds compile at -O1 with line tables only (-g1), as the sanitizers' own
# documents advise: their reports keep file:line, and on 2 cores the build took a third less
# time than at RelWithDebInfo's -O2 -g (a test file: 60 s against 25 s).
SAN_FLAGS := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"

test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja $(SAN_FLAGS) -DVKX3D_SANITIZE=ON
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	$(SAN_ENV) ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

# halt_on_error: a data race fails the test that found it. second_deadlock_stack: both stacks
# of a lock-order report.
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) -G Ninja $(SAN_FLAGS) -DVKX3D_TSAN=ON
	cmake --build $(TSAN_BUILD) -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS)

# clang is only needed here, so `make test` does not install it.
deps-fuzz:
	@$(MAKE) --no-print-directory deps PACKAGES="clang nlohmann-json3-dev libtinygltf-dev libdraco-dev libmeshoptimizer-dev duktape-dev libtinyxml2-dev liblcms2-dev libfreetype-dev fonts-dejavu-core fonts-dejavu-extra zlib1g-dev libglm-dev libstb-dev cmake ninja-build pkg-config"

# New inputs go to $(FUZZ_BUILD)/corpus, findings (crash-*, timeout-*, oom-*) to
# $(FUZZ_BUILD)/findings/; libFuzzer exits non-zero on a finding, so this target fails.
fuzz: deps-fuzz
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DVKX3D_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS)
	@mkdir -p $(FUZZ_BUILD)/corpus $(FUZZ_BUILD)/findings
	$(FUZZ_BUILD)/fuzz_scene -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -max_len=65536 -dict=tests/fuzz/x3d.dict -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/findings/ $(FUZZ_BUILD)/corpus scenes tests/bad
	@mkdir -p $(FUZZ_BUILD)/corpus-classic $(FUZZ_BUILD)/corpus-json
	VKX3D_FUZZ_ENCODING=classic $(FUZZ_BUILD)/fuzz_scene -max_total_time=$(FUZZ_FRONT_END_SECONDS) \
	  -timeout=10 -rss_limit_mb=2048 -max_len=65536 -dict=tests/fuzz/x3d.dict -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/findings/classic- $(FUZZ_BUILD)/corpus-classic \
	  tests/encodings/classic tests/encodings/vrml97
	$(FUZZ_BUILD)/fuzz_scene -max_total_time=$(FUZZ_FRONT_END_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -max_len=65536 -dict=tests/fuzz/x3d.dict -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/findings/json- $(FUZZ_BUILD)/corpus-json tests/encodings/json
	@mkdir -p $(FUZZ_BUILD)/corpus-gltf $(FUZZ_BUILD)/seeds-gltf
	cp tests/bad/gltf_*.gltf $(FUZZ_BUILD)/seeds-gltf/
	-cp $(CURDIR)/../shared/gltf/Box/Box.glb $(CURDIR)/../shared/gltf/AnimatedTriangle/AnimatedTriangle.gltf \
	  $(CURDIR)/../shared/gltf/SimpleSkin/SimpleSkin.gltf $(CURDIR)/../shared/gltf/BoxAnimated/BoxAnimated.glb \
	  $(CURDIR)/../shared/gltf/BoxMeshopt/BoxMeshopt.glb \
	  $(FUZZ_BUILD)/seeds-gltf/ 2>/dev/null
	$(FUZZ_BUILD)/fuzz_scene -max_total_time=$(FUZZ_FRONT_END_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -max_len=65536 -dict=tests/fuzz/x3d.dict -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/findings/gltf- $(FUZZ_BUILD)/corpus-gltf $(FUZZ_BUILD)/seeds-gltf

floor: configure
	cmake -S $(FLOOR_SRC) -B $(BUILD)/floor -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD)/floor

# view3dscene comes from its Debian package; the driver starts one Xvfb for it.
bench: floor
	cmake --build $(BUILD) -j $(JOBS) --target vkx3d
	@command -v view3dscene > /dev/null || echo "note: view3dscene is not installed (apt-get install view3dscene); its column stays empty"
	@$(MAKE) --no-print-directory deps PACKAGES=python3-matplotlib
	$(PYTHON) bench/bench.py --vkx3d $(BUILD)/vkx3d --floor $(BUILD)/floor/floor --rss-curve docs/batch_rss.png $(BENCH_ARGS)
	@if $(PY_VENV)/bin/python -c 'import vkx3d' 2> /dev/null; then \
	  $(PY_VENV)/bin/python bench/python_batch.py --vkx3d $(BUILD)/vkx3d; \
	else echo "note: no Python package in $(PY_VENV) (make test-python builds it); the Python loop is not measured"; fi

bench-scaling: floor
	cmake --build $(BUILD) -j $(JOBS) --target vkx3d
	$(PYTHON) bench/bench.py --scaling --vkx3d $(BUILD)/vkx3d --floor $(BUILD)/floor/floor $(BENCH_ARGS)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD) out
