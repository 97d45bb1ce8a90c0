#!/usr/bin/env bash
# Where a build's time went, from ninja's own log (BUILD/.ninja_log): the slowest steps and
# the time per folder, for the last build of each output (ninja appends, so an output built
# twice counts once, its newest entry).
#   scripts/build-profile.sh [BUILD_DIR] [N]     (default build/release, 15 rows)
# Step times are wall times under ninja's parallelism (4 jobs on 2 cores by default), so
# compare them within one build or between builds made the same way (docs/building.md).
set -euo pipefail
build=${1:-build/release}
rows=${2:-15}
log="$build/.ninja_log"
[[ -f "$log" ]] || { echo "build-profile: no $log (build first)" >&2; exit 1; }

# Newest entry per output: "seconds<TAB>output".
newest=$(awk -F'\t' '!/^#/ { t[$4] = ($2 - $1) / 1000 } END { for (o in t) printf "%.1f\t%s\n", t[o], o }' "$log")

echo "== $build: $(wc -l <<<"$newest") steps, $(awk -F'\t' '{ s += $1 } END { printf "%.0f", s }' <<<"$newest") s of step time"
echo
echo "-- the $rows slowest steps (s)"
sort -t$'\t' -k1,1nr <<<"$newest" | head -n "$rows" | awk -F'\t' '{ printf "%7.1f  %s\n", $1, $2 }'
echo
echo "-- step time per folder (s, steps)"
awk -F'\t' '{
    folder = $2
    sub(/\/CMakeFiles\/.*/, "", folder)      # objects: the target'"'"'s folder
    if (folder == $2) folder = "(links, tests lists, other)"
    s[folder] += $1; n[folder]++
  } END { for (f in s) printf "%7.1f %4d  %s\n", s[f], n[f], f }' <<<"$newest" | sort -k1,1nr | head -n "$rows"
