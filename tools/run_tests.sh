#!/usr/bin/env bash
# Runs the whole test suite of the workspace (after `make build`): every gtest and rostest
# registered with catkin, the pytest suites of the packages, and catkin_lint on every package.
# Ends with one line `N passed, N failed[, N skipped]` and exits non-zero on any failure.
set -o pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
root=$(pwd)
results="$root/build/test_results"
rm -rf "$results"
mkdir -p "$results"
# shellcheck disable=SC1091
source devel/setup.bash
t_start=$SECONDS
phase() { echo "== $1 ($(date +%T), $((SECONDS - t_start)) s into the tests)"; }

phase "building the tests (gtest binaries and test-only executables, -j${JOBS:-2})"
# `run_tests` below must run -j1, and would then also compile the test binaries one at a time
# (about 7 minutes on this machine); built here in parallel first. A build error shows up again
# in run_tests, which records it as a failure.
catkin_make tests -j"${JOBS:-2}" -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$root/build/build_tests.log" 2>&1 ||
  echo "building the tests failed (see build/build_tests.log); run_tests reports it"

phase "gtests and rostests (catkin run_tests)"
# One test at a time: the machine has two cores and the rostests run simulators.
catkin_make run_tests -j1 -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$root/build/run_tests.log" 2>&1
rc=$?
grep -E '^\[ *(  OK|  FAILED|  PASSED) *\]|^\[ROSTEST\]|^ \* RESULT|^\[Testcase' "$root/build/run_tests.log" || true
if [ $rc -ne 0 ]; then
  # A test that does not build is a failure, not a silently missing result.
  echo "run_tests exited with $rc; build errors:"
  grep -E 'error|Error' "$root/build/run_tests.log" | head -30
  mkdir -p "$results/build"
  printf '<testsuite name="build" tests="1" failures="1"><testcase classname="build" name="run_tests"><failure message="catkin_make run_tests exited with %s (see build/run_tests.log)"/></testcase></testsuite>\n' "$rc" > "$results/build/run_tests.xml"
fi

phase "pytest"
for d in src/*/; do
  pkg=$(basename "$d")
  if [ -d "$d/test" ] && compgen -G "$d/test/test_*.py" >/dev/null; then
    mkdir -p "$results/$pkg"
    /usr/bin/python3 -m pytest -q -p no:cacheprovider "$d/test" --junitxml="$results/$pkg/pytest-$pkg.xml" || true
  fi
done

phase "catkin_lint"
mkdir -p "$results/catkin_lint"
/usr/bin/python3 tools/lint_to_junit.py "$results/catkin_lint/catkin_lint.xml" src

phase "summary"
/usr/bin/python3 tools/test_summary.py "$results"
