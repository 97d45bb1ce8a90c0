#!/usr/bin/env bash
# Builds and runs the test suite.
#
#   scripts/test.sh            the whole suite (the README's test command, what CI runs):
#     1. release preset: configure, build, ctest
#     2. install it to build/install and build, test and run the out-of-tree plugin example
#        against that install (scripts/test-out-of-tree.sh)
#     3. asan preset (AddressSanitizer with leak detection + UndefinedBehaviorSanitizer):
#        configure, build, ctest (without the whole-mission tests, label mission_integration)
#   scripts/test.sh --quick [CTEST ARGS...]
#                              the local loop: the release build and the tests that neither
#                              render nor run whole missions (labels render, mission_integration);
#                              extra arguments go to ctest, e.g. -R '^tracking' for one package
#                              (docs/building.md)
#
# Every step runs even when an earlier independent one failed, so one run shows every
# failure. Exits non-zero on any failure. At the end it prints each step's time, each build's
# compiler-cache hits, and last "summary: N passed, M failed" (M counts failed tests and
# failed steps).
set -uo pipefail
cd "$(dirname "$0")/.."

quick=false
ctest_extra=()
if [[ "${1:-}" == "--quick" ]]; then
  quick=true
  shift
  ctest_extra=("$@")
elif (($#)); then
  echo "usage: $0 [--quick [CTEST ARGS...]]" >&2
  exit 2
fi

logs=build/test-logs
mkdir -p "$logs"
passed=0
failed=0
failed_steps=()
step_report=()
t_start=$SECONDS

# ccache_counts: "HITS MISSES" of the compiler cache so far (nothing without ccache).
ccache_counts() {
  command -v ccache >/dev/null || return 0
  ccache --print-stats 2>/dev/null | awk -F'\t' '
    $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" { hits += $2 }
    $1 == "cache_miss" { misses += $2 }
    END { print hits + 0, misses + 0 }'
}

# step NAME COMMAND...: runs COMMAND with its output shown and kept in a log; records the
# outcome, the time it took and, for a build, the compiler-cache hits; adds the counts of a
# ctest run to the totals.
step() {
  local name=$1
  shift
  local log="$logs/${name// /_}.log"
  local t0=$SECONDS
  local cache_before
  cache_before=$(ccache_counts)
  echo
  echo "=== $name: $*"
  "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  local dt=$((SECONDS - t0))
  local extra=""
  # ctest's closing line: "100% tests passed, 0 tests failed out of 57"
  local counts
  counts=$(grep -Eo '[0-9]+ tests failed out of [0-9]+' "$log" | tail -1 || true)
  if [[ -n "$counts" ]]; then
    local nfail=${counts%% *}
    local ntotal=${counts##* }
    passed=$((passed + ntotal - nfail))
    failed=$((failed + nfail))
    extra=" ($((ntotal - nfail))/$ntotal tests passed)"
  fi
  if [[ "$name" == *build* && -n "$cache_before" ]]; then
    local cache_after hits misses
    cache_after=$(ccache_counts)
    hits=$(( ${cache_after% *} - ${cache_before% *} ))
    misses=$(( ${cache_after#* } - ${cache_before#* } ))
    if ((hits + misses > 0)); then
      extra+=" (ccache: $hits hits, $misses misses, $((100 * hits / (hits + misses)))% hit rate)"
    else
      extra+=" (ccache: nothing compiled)"
    fi
  fi
  local minutes
  minutes=$(printf '%d:%02d' $((dt / 60)) $((dt % 60)))
  if ((rc == 0)); then
    step_report+=("  ok      ${minutes}  $name$extra")
    return 0
  fi
  # A ctest run that failed already counts its failed tests; count any other step once.
  if [[ -z "$counts" || "${counts%% *}" == 0 ]]; then failed=$((failed + 1)); fi
  failed_steps+=("$name")
  step_report+=("  FAILED  ${minutes}  $name$extra (log: $log)")
  return 1
}

# install_fresh BUILD PREFIX: a clean install, so no plugin left by an older build is tested.
install_fresh() {
  rm -rf "$2" && cmake --install "$1" --prefix "$2"
}

if $quick; then
  if step "release configure" cmake --preset release &&
     step "release build" cmake --build --preset release; then
    step "quick tests" ctest --preset release -LE 'render|mission_integration' "${ctest_extra[@]}"
  fi
else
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
fi

echo
echo "=== test.sh: $(printf '%d:%02d' $(((SECONDS - t_start) / 60)) $(((SECONDS - t_start) % 60))) (min:s) in all"
printf '%s\n' "${step_report[@]}"
if command -v ccache >/dev/null; then
  echo "compiler cache: $(ccache --show-config 2>/dev/null | awk -F' = ' '/cache_dir =/ {print $2; exit}' | sed 's/^(.*) //')," \
       "$(ccache --print-stats 2>/dev/null | awk -F'\t' '$1 == "cache_size_kibibyte" { printf "%.1f GiB", $2 / 1048576 }') in use"
else
  echo "compiler cache: none (install ccache to make rebuilds and CI fast)"
fi
if ((${#failed_steps[@]})); then
  echo "failed steps: $(IFS=,; echo "${failed_steps[*]}" | sed 's/,/, /g')"
fi
echo "summary: $passed passed, $failed failed"
((${#failed_steps[@]} == 0))
