# make build: install missing Debian packages (as root), configure and build build/cogil.
# make test:  build, then run every test through ctest.
# make test-fast: the tests not labelled slow (speech, experiment sweeps).
# make demo:  build, then walk through the guided demonstration.
# make bench: every Google Benchmark program, then `cogil bench`.
# make figures: Figs 53-56, 64, 73 and 98 (cogil experiment 1a, 1b, 2, fig98, drawn with matplotlib)
#               in out/figures/.
# make demo-ros: the pushing scenario across the ROS 1 nodes (roscore on loopback).
# make fuzz FUZZ_SECONDS=N: every libFuzzer harness of fuzz/ for N s each (clang, in build-fuzz/).
# make test-sanitize: the fast tests built with ASan + UBSan (g++, in build-asan/; .ci/run runs it).
PACKAGES := cmake g++ make libeigen3-dev nlohmann-json3-dev libcli11-dev libsqlite3-dev \
            libgtest-dev libbenchmark-dev libtinyxml2-dev libmujoco-dev libqhull-dev \
            pkg-config pocketsphinx-en-us libpocketsphinx-dev libsphinxbase-dev espeak-ng sox flite \
            pocketsphinx sphinxbase-utils sphinxtrain \
            libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libcpp-httplib-dev \
            chromium ccache nodejs \
            libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev \
            python3-matplotlib \
            libroscpp-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libtrajectory-msgs-dev \
            libvisualization-msgs-dev librosbag-dev python3-roslaunch python3-rostopic rosout \
            python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-trajectory-msgs \
            clang libclang-rt-14-dev
JOBS ?= $(shell nproc)
BUILD_TYPE ?= RelWithDebInfo
BENCH_ARGS ?=
# ccache keys paths relative to the clone, so a fresh clone elsewhere reuses what an earlier one
# compiled.
export CCACHE_BASEDIR ?= $(CURDIR)
# With -g, ccache otherwise hashes the working directory, so a clone elsewhere never hits.
export CCACHE_NOHASHDIR ?= 1
# Precompiled headers (COGIL_PCH) are cached only with these.
export CCACHE_SLOPPINESS ?= pch_defines,time_macros,include_file_mtime,include_file_ctime
# The first python3 on PATH that has matplotlib (Debian's python3-matplotlib is /usr/bin's).
PYTHON ?= $(shell for p in $$(which -a python3); do $$p -c 'import matplotlib' 2>/dev/null && { echo $$p; break; }; done)

.PHONY: build deps test test-fast demo demo-ros bench figures format clean fuzz test-sanitize

build: deps
	cmake -S . -B build -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null
	cmake --build build -j $(JOBS)

deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing Debian packages:$$missing (run 'make build' as root, or apt-get install them)"; exit 1; \
	  fi; \
	fi

test: build
	cd build && ctest --output-on-failure -j $(JOBS) --timeout 600

test-fast: build
	cd build && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE slow

demo: build
	./build/cogil demo

demo-ros: build
	./tools/demo_ros.sh

bench: build
	cmake --build build -j $(JOBS) --target benchmarks
	@set -e; while read -r program; do echo "== $$program"; "$$program" $(BENCH_ARGS); done < build/benchmarks.txt
	./build/cogil bench

figures: build
	@test -n "$(PYTHON)" || { echo "no python3 with matplotlib (apt-get install python3-matplotlib)"; exit 1; }
	./build/cogil experiment fig98 --out out/figures >/dev/null
	$(PYTHON) tools/figures/feasible_area.py out/figures/fig98.csv --out out/figures
	./build/cogil experiment 1a --out out/figures >/dev/null
	./build/cogil experiment 1b --out out/figures >/dev/null
	./build/cogil experiment 2 --out out/figures >/dev/null
	$(PYTHON) tools/figures/generalization.py out/figures --out out/figures
	$(PYTHON) tools/figures/table15.py out/figures --out out/figures
	$(PYTHON) tools/figures/push_points.py out/figures --out out/figures
	$(PYTHON) tools/figures/yoyo.py out/figures --out out/figures

format:
	git ls-files '*.h' '*.cpp' | xargs clang-format -i

FUZZ_SECONDS ?= 60
fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOGIL_FUZZ=ON \
	  -DCOGIL_BENCHMARKS=OFF >/dev/null
	cmake --build build-fuzz -j $(JOBS) --target fuzzers
	./fuzz/run.sh build-fuzz $(FUZZ_SECONDS)

# -O1 keeps the sanitizer build and its test run within CI's time; leaks are not checked (the
# third-party libraries' own allocations at exit would drown the project's).
export ASAN_OPTIONS ?= detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS ?= print_stacktrace=1:halt_on_error=1
test-sanitize: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DCOGIL_SANITIZE=ON -DCOGIL_BENCHMARKS=OFF -DCOGIL_SLOW_TESTS=OFF >/dev/null
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ctest --output-on-failure -j $(JOBS) --timeout 900 -LE slow

clean:
	rm -rf build build-fuzz build-asan
