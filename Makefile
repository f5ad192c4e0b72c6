# Thin front door over CMake + Ninja. Every target installs missing Debian packages first.
BUILD ?= build
JOBS ?= $(shell nproc)

BUILD_PACKAGES := g++ cmake ninja-build pkg-config libfmt-dev nlohmann-json3-dev \
  libboost-test-dev libboost-math-dev libcairo2-dev libpango1.0-dev libgif-dev libkainjow-mustache-dev libcli11-dev libtbb-dev \
  nettle-dev \
  fonts-dejavu-core \
  help2man man-db python3-yaml
# help2man makes the man page at build time; man-db (man -l) and python3-yaml are for the install
# and CITATION.cff tests.
# TeX for report.pdf; poppler-utils and python3 for the test that reads the rendered report
# (tests/report_check.py, in `make test`).
REPORT_PACKAGES := latexmk texlive-latex-base texlive-latex-recommended texlive-fonts-recommended \
  texlive-latex-extra poppler-utils python3
# The Slurm test (ctest label slurm) brings up a one-node cluster from these (tools/slurm-cluster).
SLURM_PACKAGES := slurmctld slurmd slurm-client munge

# `make fuzz`: the libFuzzer targets (tests/fuzz), built by clang in FUZZ_BUILD with ASan and
# UBSan, each run for FUZZ_SECONDS.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 300
FUZZ_PACKAGES := clang libclang-rt-14-dev

.PHONY: all deps slurm-deps report-deps build vaup test report verify bench build-cost clean format fuzz

all: build

deps:
	@tools/install-packages $(BUILD_PACKAGES)

slurm-deps:
	@tools/install-packages $(SLURM_PACKAGES)

report-deps:
	@tools/install-packages $(REPORT_PACKAGES)

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# The binary alone (what `make report` and `make verify` need; `make build` adds the tests).
vaup: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS) --target vaup

test: build slurm-deps report-deps
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

report: vaup report-deps
	$(BUILD)/src/vaup run --config experiments/thesis.json --config experiments/verify.json
	@# Each text-versus-code difference on its own: 410 units at the defaults, about 6 CPU-min.
	$(BUILD)/src/vaup run --config experiments/text_vs_code.json --no-dataset
	$(BUILD)/src/vaup differences --write
	@# The report shows the verdict whatever it is; `make verify` is the gate.
	$(BUILD)/src/vaup verify --write --min-agreement 0
	$(BUILD)/src/vaup claims --write
	$(BUILD)/src/vaup replicates --write
	$(BUILD)/src/vaup report

verify: vaup
	$(BUILD)/src/vaup verify --write --min-agreement 0.95

# Today's build against the previous release's, trials alternating between the two binaries
# (CPU-time ratios, and whether their results agree); then the per-unit timings and the whole
# thesis suite from an empty temporary store (BENCH_SUITE=experiments/quick.json for a quick
# look). The previous release is the newest tag v* before HEAD, or else HEAD's parent commit
# (the previous commit of main), built once by tools/build-baseline under $(BUILD).
BENCH_SUITE ?= experiments/thesis.json
BENCH_BASELINE ?= $(shell git describe --tags --abbrev=0 --match 'v*' HEAD~1 2>/dev/null || echo HEAD~1)
bench: build
	$(BUILD)/src/vaup bench --baseline $$(tools/build-baseline $(BENCH_BASELINE) $(BUILD))
	$(BUILD)/src/vaup bench --suite $(BENCH_SUITE)

# Where a clean build's time goes: every unit's CPU time and memory, each target's, and the heavy
# headers (tools/build-cost; docs/performance.md shows the table).
build-cost: deps
	tools/build-cost

fuzz: deps
	@tools/install-packages $(FUZZ_PACKAGES)
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
	  -DVAUP_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz
	FUZZ_SECONDS=$(FUZZ_SECONDS) tools/fuzz-run $(FUZZ_BUILD)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD)
