# The MBot workspace. `make demo` and `make test` are the two commands a new user needs.
SHELL := /bin/bash
PY := /usr/bin/python3
# ROS tools must see Debian's python3 first (another python3 on PATH lacks rospy).
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
JOBS ?= 2
CATKIN := catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=$(PY) -DCATKIN_ENABLE_TESTING=ON

.PHONY: deps build test demo bench lint clean bags

deps:
	@echo "== deps ($$(date +%T))"
	bash tools/install_deps.sh

build: deps
	@echo "== build ($$(date +%T))"
	$(CATKIN) -j$(JOBS)

# Builds, runs every gtest, rostest and pytest and catkin_lint, then prints one summary line.
test: build
	bash tools/run_tests.sh

# The main job: autonomous exploration of the simulated maze (SLAM, planner, Pure Pursuit,
# frontiers) until COMPLETE or FAILED; a table and demo_output/ (map, map + paths PNG, rviz
# screenshot, report.json). SPEEDUP=1 for real time, WORLD= another world, DEMO=square the
# stage-one square drive, MISSION=event1|event2 a competition mission (see tools/run_demo.sh for
# every variable).
DEMO ?= explore
MISSION ?=
demo: build
	DEMO="$(DEMO)" MISSION="$(MISSION)" bash tools/run_demo.sh

bench: build
	bash tools/run_bench.sh

# Re-records every bag of bags/ from the simulator, deterministically from its seeds (bags/README.md).
bags: build
	source devel/setup.bash && bash src/mbot_bringup/scripts/record_bag.sh all

lint: deps
	catkin_lint -W2 --strict src

clean:
	rm -rf build devel install logs demo_output bench_output
