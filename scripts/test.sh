#!/usr/bin/env bash
# Runs every test suite of safe_teleop and exits non-zero when anything fails:
#   vermin (Python 3.8 syntax), ruff (lint), pip dry run (requirements-noetic.txt for 3.8),
#   pytest (core, no roscore), ctest (C++ core), legacy C++ (GCC 10, FCL 0.6.1, Eigen 3.3.9),
#   rostest (nodes against a real roscore).
# Runs scripts/setup.sh first (quick when nothing changed). Options:
#   --slow      also run the tests marked slow (SAFE_TELEOP_SLOW=1 does the same)
#   --no-setup  skip the setup step
# Each runner's summary line is printed, then one total line.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SETUP=1
PYTEST_ARGS=()
for arg in "$@"; do
  case "$arg" in
    --slow) PYTEST_ARGS+=(--slow) ;;
    --no-setup) SETUP=0 ;;
    *) echo "test.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done
if [ "$SETUP" = 1 ]; then
  bash "$ROOT/scripts/setup.sh" || { echo "test.sh: setup failed" >&2; exit 1; }
fi
# shellcheck disable=SC1091
source "$ROOT/scripts/env.sh"

OUT="$ROOT/test-results"
rm -rf "$OUT"; mkdir -p "$OUT"
export ROS_HOME="$OUT/ros_home"
export SAFE_TELEOP_TEST_RESULTS="$OUT"  # screenshots and reports written by tests
PASSED=0; FAILED=0; FAILED_SUITES=()
SUMMARIES=()

# record NAME RC PASSED FAILED SUMMARY
record() {
  PASSED=$((PASSED + $3)); FAILED=$((FAILED + $4))
  if [ "$2" -ne 0 ] && [ "$4" -eq 0 ]; then FAILED=$((FAILED + 1)); fi
  [ "$2" -ne 0 ] && FAILED_SUITES+=("$1")
  SUMMARIES+=("$1: $5")
  echo "== $1: $5"
}

PY_SOURCES=(catkin_ws/src/safe_teleop/src catkin_ws/src/safe_teleop/scripts tests scripts)

echo "== vermin (Python 3.8 compatibility)"
vermin --no-tips --violations -t=3.8- --eval-annotations --backport dataclasses \
  --backport typing "${PY_SOURCES[@]}" >"$OUT/vermin.log" 2>&1
rc=$?
if [ $rc -eq 0 ]; then record vermin 0 1 0 "Python 3.8 compatible"
else cat "$OUT/vermin.log"; record vermin $rc 0 1 "needs a Python newer than 3.8"; fi

echo "== ruff (lint)"
ruff check --quiet "${PY_SOURCES[@]}" >"$OUT/ruff.log" 2>&1
rc=$?
if [ $rc -eq 0 ]; then record ruff 0 1 0 "no lint errors"
else cat "$OUT/ruff.log"; record ruff $rc 0 1 "lint errors"; fi

echo "== pip dry run (requirements-noetic.txt for CPython 3.8, manylinux x86-64; PyPI only)"
# ~35 s with a warm pip cache, ~1 GB of wheels downloaded on a cold one; times out at 300 s.
timeout 360 python scripts/pip_dry_run_py38.py requirements-noetic.txt --timeout 300 \
  >"$OUT/pip-dry-run-py38.json" 2>&1
rc=$?
summary=$(python -c 'import json,sys; d=json.load(open(sys.argv[1])); print("%(packages)d packages in %(seconds)s s, skipped for 3.8: %(skipped)s %(reason)s" % d)' "$OUT/pip-dry-run-py38.json" 2>/dev/null || tail -c 300 "$OUT/pip-dry-run-py38.json")
if [ $rc -eq 0 ]; then record pip-py38 0 1 0 "resolves: $summary"
elif [ $rc -eq 3 ]; then record pip-py38 0 0 0 "skipped: PyPI unreachable"
else record pip-py38 $rc 0 1 "does not resolve (rc $rc): $summary"; fi

echo "== pytest (core, no roscore)"
python -m pytest -q -rs "${PYTEST_ARGS[@]}" --junitxml="$OUT/pytest.xml" 2>&1 | tee "$OUT/pytest.log"
rc=${PIPESTATUS[0]}
[ $rc -eq 5 ] && rc=0  # no tests collected is not a failure of the suite itself
line=$(grep -E '^(=+ )?[0-9]+ (passed|failed|error)' "$OUT/pytest.log" | tail -1 | sed 's/=//g; s/^ *//; s/ *$//')
p=$(echo "$line" | grep -oE '[0-9]+ passed' | grep -oE '[0-9]+' || echo 0)
f=$(echo "$line" | grep -oE '[0-9]+ (failed|error)' | grep -oE '[0-9]+' | paste -sd+ | bc 2>/dev/null || echo 0)
record pytest $rc "${p:-0}" "${f:-0}" "${line:-no summary}"

echo "== ctest (C++ core)"
ctest --test-dir build --output-on-failure 2>&1 | tee "$OUT/ctest.log"
rc=${PIPESTATUS[0]}
line=$(grep -E 'tests passed, [0-9]+ tests failed' "$OUT/ctest.log" | tail -1)
total=$(echo "$line" | grep -oE 'out of [0-9]+' | grep -oE '[0-9]+' || echo 0)
f=$(echo "$line" | grep -oE '[0-9]+ tests failed' | grep -oE '[0-9]+' || echo 0)
record ctest $rc $(( ${total:-0} - ${f:-0} )) "${f:-0}" "${line:-no summary}"

echo "== legacy C++ (core + gtests with Debian bullseye's GCC 10, FCL 0.6.1 and Eigen 3.3.9, private prefix)"
# ~2 min cold (apt download of 13 .debs, ~45 MB, from deb.debian.org), ~15 s when warm.
timeout 600 bash scripts/legacy_build.sh >"$OUT/legacy-build.log" 2>&1
rc=$?
line=$(grep -E '^legacy: (done|FAILED)|unreachable' "$OUT/legacy-build.log" | tail -1)
total=$(grep -oE 'out of [0-9]+' "$OUT/legacy-build.log" | grep -oE '[0-9]+' | tail -1)
if [ $rc -eq 0 ]; then record legacy-cpp 0 "${total:-1}" 0 "${line#legacy: }"
elif [ $rc -eq 3 ]; then record legacy-cpp 0 0 0 "skipped: Debian bullseye unreachable"
else tail -n 40 "$OUT/legacy-build.log"; record legacy-cpp $rc 0 1 "${line:-failed (rc $rc)}"; fi

echo "== rostest (nodes against a real roscore)"
RT_PASSED=0; RT_FAILED=0; RT_RC=0
for test_file in tests/rostest/*.test; do
  name=$(basename "$test_file" .test)
  # Under a virtual X server: the rviz tests render for real and take screenshots.
  xvfb-run -a -s "-screen 0 1024x768x24" \
    rostest --text --pkgdir="$ROOT/catkin_ws/src/safe_teleop" --package=safe_teleop \
    "$test_file" >"$OUT/rostest-$name.log" 2>&1
  rc=$?
  tests=$(grep -E '^ \* TESTS: ' "$OUT/rostest-$name.log" | grep -oE '[0-9]+' | tail -1)
  errs=$(grep -E 'ERRORS: ' "$OUT/rostest-$name.log" | grep -oE '[0-9]+' | tail -1)
  fails=$(grep -E 'FAILURES: ' "$OUT/rostest-$name.log" | grep -oE '[0-9]+' | tail -1)
  bad=$(( ${errs:-0} + ${fails:-0} ))
  if [ $rc -ne 0 ] || [ -z "$tests" ] || [ $bad -gt 0 ]; then
    echo "---- rostest $name failed (rc $rc); last lines of its log:"
    tail -n 40 "$OUT/rostest-$name.log"
    RT_RC=1; [ $bad -eq 0 ] && bad=1
  fi
  echo "   $name: ${tests:-0} tests, $bad failed"
  RT_PASSED=$(( RT_PASSED + ${tests:-0} - (bad < ${tests:-0} ? bad : ${tests:-0}) ))
  RT_FAILED=$(( RT_FAILED + bad ))
done
record rostest $RT_RC $RT_PASSED $RT_FAILED "$RT_PASSED passed, $RT_FAILED failed"

echo
echo "================ summary"
for s in "${SUMMARIES[@]}"; do echo "  $s"; done
if [ "${#FAILED_SUITES[@]}" -gt 0 ]; then
  echo "  failing suites: ${FAILED_SUITES[*]}"
fi
echo "total: $PASSED passed, $FAILED failed"
[ "$FAILED" -eq 0 ] && [ "${#FAILED_SUITES[@]}" -eq 0 ]
