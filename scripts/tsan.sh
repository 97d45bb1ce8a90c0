#!/usr/bin/env bash
# ThreadSanitizer on the code that runs threads (issue 17): the executor's parallel runner and
# watchdog, hot swap and the file watch, the control socket, the sequencer beside the cycles.
# The tsan preset builds the framework, its small plugins (core, demo, test, sequencing) and
# their tests, without the vision package and the simulator; then every test of that tree runs
# under TSan. Not part of scripts/test.sh (docs/reliability.md gives its time and result).
# Left out by the preset: the 1000-reload soak (it measures resident memory, which TSan's own
# shadow and metadata grow with every dlopen) and the plugin-reference check (the reference
# lists the vision and simulator packages this tree does not build).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset tsan > /dev/null
cmake --build --preset tsan -j "${JOBS:-2}"
ctest --preset tsan "$@"
