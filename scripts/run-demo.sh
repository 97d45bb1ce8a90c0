#!/usr/bin/env bash
# Builds agarre (release preset) and runs the main job: today the demo task, which
# exercises plugins, a composite behavior with delayed feedback, parallel image branches,
# signals and the executor. Extra arguments go to `agarre run` (e.g. --cycles 50).
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset release
cmake --build --preset release
build/release/bin/agarre run tasks/demo.xml "$@"
