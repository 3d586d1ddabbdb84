# kinhls top-level Makefile. `make test` is what CI runs (.ci/run).
#   make          build everything (generated RTL, C model, cosimulation, tools); runs nothing
#   make run      set-up, build, then the main job (report of every core)
#   make test     set-up, build, then the whole test suite (incl. ASan+UBSan unit tests)
#   make rtl      generate every kernel family's RTL, headers and manifests only (build/gen)
#   make lint     verilator --lint-only -Wall on every generated core and bus wrapper (their
#                 manifests); hls/ as C99 and C++17, -Werror;
#                 hls/ held to the HLS subset (scripts/hls_check.py)
#   make synth    CORE=<core> [VARIANT=pipe|fold|...] [II=<n>]: Yosys gate count and ECP5 P&R of
#                 one variant -> build/synth; II=<n> takes the variant whose manifest II is n (of
#                 several, the kernel's and the first in the manifest, said on stderr; of none,
#                 exit 2 and the IIs the core has); SYNTH_FLAGS= passes e.g. --one-yosys --freq 100
#   make pareto   CORE=<core> [POINTS=<variants or IIs>] [DASK_SCHEDULER=<address>]: synth of
#                 each II/variant point of the core's kernel through Dask distributed, and the
#                 area-throughput front -> results/pareto/<core>.json, .csv (scripts/pareto.py;
#                 PARETO_FLAGS= passes e.g. --freq 100 --no-generic --one-yosys)
#   make test-long  the cosimulations with 10M vectors each (the default is 10^5), every core's
#                 dataflow-graph variants among them
#   make fuzz     the libFuzzer targets of tests/fuzz, FUZZ_TIME (60) seconds each
#   make test-cross the C models and the driver for arm, aarch64, riscv64 (under qemu) and a
#                 Cortex-M4 archive without libm (scripts/test_cross.sh; not part of make test)
#   make bench    poses/s of the DH references (Eigen, KDL) and C models on this CPU -> build/bench
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
PY ?= python3
CORE ?= cv32
SPEED ?= 8
VARIANT ?=
II ?=
SYNTH_FLAGS ?=
POINTS ?=
DASK_SCHEDULER ?=
PARETO_FLAGS ?=

DEPS_STAMP := $(BUILD)/.deps-ok
GEN_INC = $(addprefix -I,$(BUILD)/gen/ $(wildcard $(BUILD)/gen/cordic/*/ $(BUILD)/gen/biped/*/ $(BUILD)/gen/dh/*/ $(BUILD)/gen/fp/))
STRICT := -Wall -Wextra -Werror -Wno-unknown-pragmas -Wno-unused-label

.PHONY: all build run test test-unit test-cosim test-sanitize test-long fuzz test-cross rtl lint synth synth-all pareto bench report deps clean

all: build

$(DEPS_STAMP): scripts/deps.sh
	scripts/deps.sh

deps: $(DEPS_STAMP)

$(BUILD)/release/CMakeCache.txt: $(DEPS_STAMP)
	cmake -S . -B $(BUILD)/release -G Ninja -DCMAKE_BUILD_TYPE=Release

build: $(BUILD)/release/CMakeCache.txt
	cmake --build $(BUILD)/release -j $(JOBS)
	@mkdir -p $(BUILD)/bin && cp -f $(BUILD)/release/bin/* $(BUILD)/bin/ 2>/dev/null || true

$(BUILD)/asan/CMakeCache.txt: $(DEPS_STAMP)
	cmake -S . -B $(BUILD)/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKH_SANITIZE=ON -DKH_WITH_RTL=OFF

rtl: $(DEPS_STAMP)
	$(PY) -m rtl_gen all --out $(BUILD)/gen

test: build test-sanitize
	cd $(BUILD)/release && ctest --output-on-failure -j $(JOBS)

test-sanitize: $(BUILD)/asan/CMakeCache.txt
	cmake --build $(BUILD)/asan -j $(JOBS)
	cd $(BUILD)/asan && ctest --output-on-failure -j $(JOBS) -L unit

test-cross: $(DEPS_STAMP)
	scripts/test_cross.sh $(BUILD) $(JOBS)

# libFuzzer targets (tests/fuzz), FUZZ_TIME seconds each, in a clang build of their own (build/fuzz)
FUZZ_TIME ?= 60
fuzz: $(DEPS_STAMP)
	scripts/fuzz.sh $(BUILD) $(FUZZ_TIME)

test-long: build
	cmake -DKH_COSIM_ALL=ON $(BUILD)/release && cmake --build $(BUILD)/release -j $(JOBS)
	for t in $(BUILD)/release/bin/cosim_*; do $$t --vectors 10000000 || exit 1; done

run: build
	scripts/report_cores.py --build $(BUILD)
	@echo
	scripts/report_biped.py --build $(BUILD)
	@echo
	scripts/report_dh.py --build $(BUILD)
	@echo
	scripts/report_fp.py --build $(BUILD)

lint: rtl
	$(PY) scripts/lint_rtl.py --build $(BUILD)
	@set -e; for f in hls/primitives/*.c hls/kernels/*.c hls/top/*.c; do \
	  gcc -std=c99 $(STRICT) -Ihls/primitives -Ihls/kernels -Ihls/top $(GEN_INC) -c $$f -o /dev/null; \
	  g++ -x c++ -std=c++17 $(STRICT) -Ihls/primitives -Ihls/kernels -Ihls/top $(GEN_INC) -c $$f -o /dev/null; done; \
	  echo "lint: hls/ clean as C99 and C++17 ($(STRICT))"
	$(PY) scripts/hls_check.py hls/

synth: rtl
	$(PY) scripts/synth.py --core $(CORE) $(if $(VARIANT),--variant $(VARIANT)) $(if $(II),--ii $(II)) \
	  --speed $(SPEED) --build $(BUILD) $(SYNTH_FLAGS)

# the sweep's tasks run on Dask distributed (build/venv): a LocalCluster sized to this machine's
# memory, or the scheduler at DASK_SCHEDULER
pareto: rtl
	$(BUILD)/venv/bin/python scripts/pareto.py --core $(CORE) $(if $(POINTS),--points "$(POINTS)") \
	  $(if $(DASK_SCHEDULER),--scheduler $(DASK_SCHEDULER)) --speed $(SPEED) --build $(BUILD) $(PARETO_FLAGS)

# benchmarks, not tests: results/s of the C models, the references and the Verilated cores on this
# CPU, and instructions per item under callgrind; summary in $(BUILD)/bench/BENCH.md
bench: build
	@mkdir -p $(BUILD)/bench
	cmake --build $(BUILD)/release --target bench_rtl -j $(JOBS)
	for b in bench_dh bench_kernels bench_rtl; do \
	  $(BUILD)/release/bin/$$b --benchmark_out=$(BUILD)/bench/$$b.json --benchmark_out_format=json || exit 1; done
	$(PY) scripts/insn_count.py --build $(BUILD)
	$(PY) scripts/bench_summary.py --build $(BUILD)

# the measured report: the seed tables side by side, make bench's results
# and plots, in $(BUILD)/report/REPORT.md; matplotlib from the build venv
report: bench rtl
	$(BUILD)/venv/bin/python scripts/report.py --build $(BUILD)

synth-all: rtl
	$(PY) scripts/synth.py --all --build $(BUILD) $(SYNTH_FLAGS)

clean:
	rm -rf $(BUILD)/release $(BUILD)/asan $(BUILD)/gen $(BUILD)/bin $(BUILD)/synth $(BUILD)/cross
