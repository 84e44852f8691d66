# valgus: `make demo` and `make test` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: all deps build demo test bench clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/valgus render examples/demo.json -o out/demo.png
	@echo "wrote out/demo.png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench:
	@bash scripts/install-deps.sh --bench
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DVALGUS_BENCH=ON > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	bash bench/run.sh $(BUILD)
	bash bench/ray_run.sh $(BUILD)

clean:
	rm -rf $(BUILD) out
