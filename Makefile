# The MBot workspace. `make demo` and `make test` are the two commands a new user needs.
SHELL := /bin/bash
PY := /usr/bin/python3
# ROS tools must see Debian's python3 first (another python3 on PATH lacks rospy).
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
JOBS ?= 2
CATKIN := catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=$(PY) -DCATKIN_ENABLE_TESTING=ON

.PHONY: deps build test demo bench lint clean

deps:
	bash tools/install_deps.sh

build: deps
	$(CATKIN) -j$(JOBS)

# Builds, runs every gtest, rostest and pytest and catkin_lint, then prints one summary line.
test: build
	bash tools/run_tests.sh

demo: build
	bash tools/run_demo.sh

bench: build
	bash tools/run_bench.sh

lint: deps
	catkin_lint -W2 --strict src

clean:
	rm -rf build devel install logs demo_output bench_output
