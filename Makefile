# Thin wrapper: scripts/install-deps installs, CMakePresets.json configures and builds.
#   make run    install, build, open the GUI on the demo cell (headless demo without a display)
#   make test   install, build, run the whole test suite through ctest
#   make bench  build and run the benchmarks
#   make package  build the release (package preset) and its Debian package, build/package/weldcell_*.deb
#   make asan   build the asan preset (ASan + UBSan, GUI off) and run the core and CLI tests
#               (those labelled slow run once, in make test)
#   make fuzz   build the libFuzzer targets and run each FUZZ_SECONDS (default 600), see scripts/fuzz
PRESET ?= $(if $(CI),ci,dev)
JOBS   ?= $(shell nproc)

.PHONY: run test build deps bench package asan fuzz format clean

deps:
	@./scripts/install-deps

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET) -j $(JOBS)

run: build
	@./scripts/run-demo build/$(PRESET)

test: build
	./scripts/run-tests build/$(PRESET) $(PRESET)

package: deps
	cmake --preset package
	cmake --build --preset package -j $(JOBS)
	@ls -l build/package/weldcell_*.deb

asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/.ci/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --preset asan -j $(JOBS) -L core -LE slow

fuzz:
	./scripts/fuzz

bench: build
	@for b in build/$(PRESET)/bench/bench_*; do echo "== $$b"; $$b; done

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build
