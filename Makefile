# Thin front door over CMake + Ninja. Every target installs missing Debian packages first.
BUILD ?= build
JOBS ?= $(shell nproc)

BUILD_PACKAGES := g++ cmake ninja-build pkg-config libfmt-dev nlohmann-json3-dev \
  libboost-test-dev libcairo2-dev libpango1.0-dev libkainjow-mustache-dev libcli11-dev libtbb-dev \
  fonts-dejavu-core

.PHONY: all deps build test report bench clean format

all: build

deps:
	@tools/install-packages $(BUILD_PACKAGES)

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

report: build
	@echo "nothing to report yet: the study pipeline (issue 5) is not in place"

bench: build
	$(BUILD)/src/vaup bench

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)
