#!/usr/bin/env bash
# Builds docs/examples/out-of-tree-plugin against an installed agarre (no source tree
# involved), runs its CTest (contract kit and task validation), then runs its task with
# the installed `agarre run` and checks what the plugin did to the command.
#   scripts/test-out-of-tree.sh PREFIX
set -euo pipefail

if (($# != 1)); then
  echo "usage: $0 PREFIX   (an agarre install prefix, e.g. build/install)" >&2
  exit 2
fi
prefix=$(cd "$1" && pwd)
example=$(cd "$(dirname "$0")/../docs/examples/out-of-tree-plugin" && pwd)
agarre="$prefix/bin/agarre"
[[ -x "$agarre" ]] || { echo "test-out-of-tree: no agarre in $prefix/bin" >&2; exit 1; }

build=$(mktemp -d "${TMPDIR:-/tmp}/agarre-oot.XXXXXX")
trap 'rm -rf "$build"' EXIT

echo "== out-of-tree example: configure and build against $prefix"
cmake -S "$example" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_COMPILE_WARNING_AS_ERROR=ON
cmake --build "$build"

echo "== out-of-tree example: ctest"
ctest --test-dir "$build" --output-on-failure

echo "== out-of-tree example: agarre run tasks/shaped_command.xml"
out="$build/run.log"
AGARRE_PLUGIN_PATH="$build/plugins" "$agarre" run "$example/tasks/shaped_command.xml" --clock free --quiet \
  >"$out" 2>&1 || { cat "$out"; echo "test-out-of-tree: agarre run failed" >&2; exit 1; }
cat "$out"
# The shaped command must have been printed and must stay within the saturation limits.
awk '/shaped *=/ { n++; v = $NF + 0; if (v > 0.8 || v < -0.8) bad++ }
     END { if (n == 0) { print "test-out-of-tree: no shaped values printed"; exit 1 }
           if (bad)    { print "test-out-of-tree: " bad " shaped value(s) outside [-0.8, 0.8]"; exit 1 } }' "$out"
grep -q "stopped after 200 cycles" "$out" || { echo "test-out-of-tree: the task did not run 200 cycles" >&2; exit 1; }
echo "test-out-of-tree: ok"
