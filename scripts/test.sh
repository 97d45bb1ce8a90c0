#!/usr/bin/env bash
# Builds and runs the whole test suite:
#   1. release preset: configure, build, ctest
#   2. install it to build/install and build, test and run the out-of-tree plugin example
#      against that install (scripts/test-out-of-tree.sh)
#   3. asan preset (AddressSanitizer with leak detection + UndefinedBehaviorSanitizer):
#      configure, build, ctest
# Every step runs even when an earlier independent one failed, so one run shows every
# failure. Exits non-zero on any failure; the last line is "summary: N passed, M failed"
# (M counts failed tests and failed steps).
set -uo pipefail
cd "$(dirname "$0")/.."

logs=build/test-logs
mkdir -p "$logs"
passed=0
failed=0
failed_steps=()
step_report=()
t_start=$SECONDS

# step NAME COMMAND...: runs COMMAND with its output shown and kept in a log; records the
# outcome and the time it took; adds the counts of a ctest run to the totals.
step() {
  local name=$1
  shift
  local log="$logs/${name// /_}.log"
  local t0=$SECONDS
  echo
  echo "=== $name: $*"
  "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  local dt=$((SECONDS - t0))
  # ctest's closing line: "100% tests passed, 0 tests failed out of 57"
  local counts
  counts=$(grep -Eo '[0-9]+ tests failed out of [0-9]+' "$log" | tail -1 || true)
  local tests=""
  if [[ -n "$counts" ]]; then
    local nfail=${counts%% *}
    local ntotal=${counts##* }
    passed=$((passed + ntotal - nfail))
    failed=$((failed + nfail))
    tests=" ($((ntotal - nfail))/$ntotal tests passed)"
  fi
  if ((rc == 0)); then
    step_report+=("  ok      ${dt}s  $name$tests")
    return 0
  fi
  # A ctest run that failed already counts its failed tests; count any other step once.
  if [[ -z "$counts" || "${counts%% *}" == 0 ]]; then failed=$((failed + 1)); fi
  failed_steps+=("$name")
  step_report+=("  FAILED  ${dt}s  $name$tests (log: $log)")
  return 1
}

# install_fresh BUILD PREFIX: a clean install, so no plugin left by an older build is tested.
install_fresh() {
  rm -rf "$2" && cmake --install "$1" --prefix "$2"
}

# Release build, its tests, the installed package and the out-of-tree example.
if step "release configure" cmake --preset release &&
   step "release build" cmake --build --preset release; then
  step "release tests" ctest --preset release
  if step "install" install_fresh build/release build/install; then
    step "out-of-tree example" bash scripts/test-out-of-tree.sh build/install
  fi
fi

# Sanitizer build and its tests. ASAN_OPTIONS/UBSAN_OPTIONS come from the asan test preset.
if step "asan configure" cmake --preset asan &&
   step "asan build" cmake --build --preset asan; then
  step "asan tests" ctest --preset asan
fi

echo
echo "=== test.sh: $((SECONDS - t_start)) s in all"
printf '%s\n' "${step_report[@]}"
if ((${#failed_steps[@]})); then
  echo "failed steps: $(IFS=,; echo "${failed_steps[*]}" | sed 's/,/, /g')"
fi
echo "summary: $passed passed, $failed failed"
((${#failed_steps[@]} == 0))
