# Thin front door over CMake + Ninja. Every target installs missing Debian packages first.
BUILD ?= build
JOBS ?= $(shell nproc)

BUILD_PACKAGES := g++ cmake ninja-build pkg-config libfmt-dev nlohmann-json3-dev \
  libboost-test-dev libboost-math-dev libcairo2-dev libpango1.0-dev libkainjow-mustache-dev libcli11-dev libtbb-dev \
  nettle-dev \
  fonts-dejavu-core
# Only `make report` needs TeX (report.pdf); `make test` stays light.
REPORT_PACKAGES := latexmk texlive-latex-base texlive-latex-recommended texlive-fonts-recommended \
  texlive-latex-extra
# The Slurm test (ctest label slurm) brings up a one-node cluster from these (tools/slurm-cluster).
SLURM_PACKAGES := slurmctld slurmd slurm-client munge

.PHONY: all deps slurm-deps build test report verify bench clean format

all: build

deps:
	@tools/install-packages $(BUILD_PACKAGES)

slurm-deps:
	@tools/install-packages $(SLURM_PACKAGES)

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

test: build slurm-deps
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

report: build
	@tools/install-packages $(REPORT_PACKAGES)
	$(BUILD)/src/vaup run --config experiments/thesis.json --config experiments/verify.json
	@# Each text-versus-code difference on its own: 410 units at the defaults, about 6 CPU-min.
	$(BUILD)/src/vaup run --config experiments/text_vs_code.json --no-dataset
	$(BUILD)/src/vaup differences --write
	@# The report shows the verdict whatever it is; `make verify` is the gate.
	$(BUILD)/src/vaup verify --write --min-agreement 0
	$(BUILD)/src/vaup claims --write
	$(BUILD)/src/vaup report

verify: build
	$(BUILD)/src/vaup verify --write

# The per-unit timings, then the whole thesis suite from an empty temporary store (about
# 10 minutes on 2 cores); BENCH_SUITE=experiments/quick.json for a quick look.
BENCH_SUITE ?= experiments/thesis.json
bench: build
	$(BUILD)/src/vaup bench --suite $(BENCH_SUITE)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)
