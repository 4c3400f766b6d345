# Thin wrapper around CMake: the two README commands are `make run` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
RUN_ARGS ?=
# The main job: the network-level case study on the embedded default.
MAIN_JOB ?= design

.PHONY: all deps configure build run test regenerate bench format clean cli-docs

all: build

deps:
	@bash scripts/install-deps.sh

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

# Rewrite generated/ from specs/ with the code generator.
regenerate: configure
	@cmake --build $(BUILD) --target regenerate -j $(JOBS)

# The project's benchmark command (figures recorded in docs/BENCHMARKS.md).
bench: build
	$(BUILD)/bin/hisnet bench

# Rewrite docs/CLI.md from every command's --help (tested against the program).
cli-docs: build
	@bash scripts/cli-docs.sh $(BUILD)/bin/hisnet

format:
	@git ls-files '*.h' '*.cpp' | grep -v '^generated/' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
