# dsdsa front door. Every target that builds installs missing packages first.
BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build install test bench bench-callgrind bench-accuracy sanitize format lint reproduce reproduce-quick reproduce-tools clean

all: build

deps:
	@scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# make install PREFIX=DIR: tools, libdsdsa_core (.a, .so), headers (include/dsdsa), the CMake
# package (find_package(dsdsa) -> dsdsa::core), dsdsa.pc and the man pages.
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: deps
	@cmake -S . -B $(BUILD)-bench -DCMAKE_BUILD_TYPE=Release -DDSDSA_BENCH=ON >/dev/null
	@cmake --build $(BUILD)-bench -j $(JOBS)
	@for b in $(BUILD)-bench/bench/bench_*; do [ -x "$$b" ] && "$$b" || exit 1; done

# Instructions per right-hand side under valgrind callgrind (bench/rhs_callgrind.sh): the
# Shuttle reference (7 DOF), the SFU deployment (5 DOF), 10 beams x 2 modes (47 DOF).
bench-callgrind: deps
	@cmake -S . -B $(BUILD)-bench -DCMAKE_BUILD_TYPE=Release -DDSDSA_BENCH=ON $(CMAKE_ARGS) >/dev/null
	@cmake --build $(BUILD)-bench -j $(JOBS) --target rhs_callgrind
	@bench/rhs_callgrind.sh $(BUILD)-bench

# Auto's global error on every Chapter 6 file against an rkf78 rtol 1e-12 reference, with its
# right-hand sides, beside rkf78 at the same tolerances (bench/auto_accuracy.py; ~10 min on 2
# cores, the references cached in out/bench-accuracy/ref/).
bench-accuracy: build
	@$(PYTHON) bench/auto_accuracy.py $(BUILD) --jobs $(JOBS)

sanitize: deps
	@cmake -S . -B $(BUILD)-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDSDSA_SANITIZE=ON $(CMAKE_ARGS) >/dev/null
	@cmake --build $(BUILD)-sanitize -j $(JOBS)
	@cd $(BUILD)-sanitize && ctest --output-on-failure -j $(JOBS)

# The thesis figures: run every data file (make -j over a generated out/reproduce.mk) and
# write figures/ch4..ch6/*.png and figures/index.html (scripts/reproduce.py).
# REPRODUCE_SET=quick (or make reproduce-quick): one figure per chapter, short spans.
REPRODUCE_SET    ?= full
PYTHON           ?= python3
REPRODUCE_TOOLS   = dsdsa-sim dsdsa-compare dsdsa-equilibria dsdsa-butenin

reproduce-tools: configure
	@cmake --build $(BUILD) -j $(JOBS) --target $(REPRODUCE_TOOLS)

reproduce: reproduce-tools
	@$(PYTHON) scripts/reproduce.py --set $(REPRODUCE_SET) --build $(BUILD) --jobs $(JOBS)

reproduce-quick: reproduce-tools
	@$(PYTHON) scripts/reproduce.py --set quick --build $(BUILD) --jobs $(JOBS)

SOURCES = $(shell git ls-files '*.cpp' '*.hpp')

format:
	@clang-format -i $(SOURCES)

lint: configure
	@clang-tidy -p $(BUILD) --quiet --extra-arg=-Wno-unknown-warning-option $(filter %.cpp,$(SOURCES))

clean:
	rm -rf $(BUILD) $(BUILD)-bench $(BUILD)-sanitize
