# Thin wrapper around CMake: the two README commands are `make run` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
RUN_ARGS ?=
# The main job: the network-level case study on the embedded default.
MAIN_JOB ?= design

.PHONY: all deps configure build run test sanitize fuzz regenerate bench bench-python format clean cli-docs

all: build

# The test targets also install what only the tests need (GNU Octave for tests/octave/); a
# target-specific variable, so it reaches deps through build and configure, and deps runs once.
DEPS_ARGS ?=
test sanitize: DEPS_ARGS = --test
deps:
	@bash scripts/install-deps.sh $(DEPS_ARGS)

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job on the embedded default.
run: build
	$(BUILD)/bin/hisnet $(MAIN_JOB) $(RUN_ARGS)

# Every test (ctest).
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole suite built with AddressSanitizer + UndefinedBehaviorSanitizer (HISNET_SANITIZE=ON)
# in its own build folder, compiled at -O1 (the usual level under ASan: cheaper to compile than
# -O3, and stack traces that name the right frames) with ccache when it is installed
# (its cache keys include the sanitizer flags, so nothing of build/ is reused). LSAN_OPTIONS
# names the checked-in suppressions (CLN's one static allocation) for the build, whose test
# discovery runs the test binaries, and for ctest; print_suppressions=0 keeps LSan's list of
# used suppressions out of a program's output (tests compare the output of child processes).
# SANITIZE_CTEST_ARGS narrows the ctest run (e.g. -LE slow).
SANITIZE_BUILD ?= build-asan
SANITIZE_FLAGS ?= $(CMAKE_FLAGS)
SANITIZE_CTEST_ARGS ?=
CCACHE_LAUNCHER = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
SANITIZER_ENV = LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) $(SANITIZE_FLAGS) $(CCACHE_LAUNCHER) -DHISNET_SANITIZE=ON \
	  '-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG' >/dev/null
	env $(SANITIZER_ENV) cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	env $(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) \
	  $(SANITIZE_CTEST_ARGS)

# Every fuzzing harness of tests/fuzz/ (libFuzzer: clang and libclang-rt-dev) run for
# FUZZ_SECONDS each, one after the other (the ctest label fuzz, not in make test). Findings
# go to $(FUZZ_BUILD)/fuzz/<harness>/artifacts/. The GiNaC-free layers are all a parser needs;
# built at -O1, the usual level for fuzzing, which compiles faster than -O3 (ccache'd when installed).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	@command -v clang++ >/dev/null || { echo "make fuzz: needs clang++ and libclang-rt-dev" >&2; exit 2; }
	@cmake -S . -B $(FUZZ_BUILD) $(CMAKE_FLAGS) $(CCACHE_LAUNCHER) -DCMAKE_CXX_COMPILER=clang++ -DHISNET_FUZZ=ON \
	  -DHISNET_FUZZ_SECONDS=$(FUZZ_SECONDS) -DHISNET_BUILD_SYMBOLIC=OFF \
	  -DHISNET_BUILD_EXAMPLES=OFF '-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG' >/dev/null
	cmake --build $(FUZZ_BUILD) --target hisnet_fuzzers -j $(JOBS)
	env UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir $(FUZZ_BUILD) -C Fuzz -L '^fuzz$$' -V

# Rewrite generated/ from specs/ with the code generator.
regenerate: configure
	@cmake --build $(BUILD) --target regenerate -j $(JOBS)

# The project's benchmark command (figures recorded in docs/BENCHMARKS.md).
bench: build
	$(BUILD)/bin/hisnet bench

# The Python binding's cost per call beside the same calls from C++ (docs/BENCHMARKS.md).
bench-python: build
	/usr/bin/python3 bench/python_binding_bench.py $(BUILD)

# Rewrite docs/CLI.md from every command's --help (tested against the program).
cli-docs: build
	@bash scripts/cli-docs.sh $(BUILD)/bin/hisnet

format:
	@git ls-files '*.h' '*.cpp' | grep -v '^generated/' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
