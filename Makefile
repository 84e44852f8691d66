# valgus: `make demo` and `make test` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test sanitize fuzz bench clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/valgus render examples/demo.json -o out/demo.png

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The tests again under AddressSanitizer + UBSan (clang-14, build-asan),
# then 20 s of each fuzz target (docs/robustness.md).
sanitize: deps
	JOBS=$(JOBS) bash scripts/sanitize.sh

# Each fuzz target for FUZZ_SECONDS (default 60); fails on any crash.
FUZZ_SECONDS ?= 60
fuzz: deps
	JOBS=$(JOBS) FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/fuzz.sh

bench:
	@bash scripts/install-deps.sh --bench
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DVALGUS_BENCH=ON > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	bash bench/run.sh $(BUILD)
	bash bench/ray_run.sh $(BUILD)
	bash bench/outline_run.sh $(BUILD)

# make install PREFIX=/opt/valgus (default /usr/local): the command, libvalgus
# (static and shared), headers, CMake package and pkg-config file.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# make package: build/valgus_<version>_<arch>.deb (CPack); scripts/check-package.sh tests it.
package: build
	cd $(BUILD) && cpack -G DEB

clean:
	rm -rf $(BUILD) build-asan out
