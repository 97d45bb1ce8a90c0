#!/usr/bin/env bash
# Builds agarre (release preset) and runs the main job: the default grasp mission in the
# simulator (tasks/grasp_mission.xml). The 6-d.o.f. arm with its stereo head looks at a toy fish
# on the table, pre-positions, searches and tracks a grasp in both rendered images, servoes to the
# target grasp position (4 d.o.f.), closes with the finger contacts, lifts and verifies. Results
# go to out/mission/ in the source root. Extra arguments go to `agarre run` (e.g. --cycles 100).
# Other demos: tasks/perception_stereo_sequence.xml (the perception example), tasks/demo.xml.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset release
cmake --build --preset release
rm -rf out/mission
mkdir -p out/mission
build/release/bin/agarre run tasks/grasp_mission.xml --report out/mission/report.json "$@"
echo
echo "run report (states, events, outcome): $(pwd)/out/mission/report.json"
echo "time series (tcp, errors, screw, object, contacts, states): $(pwd)/out/mission/series.csv"
echo "annotated stereo video: $(pwd)/out/mission/mission.avi"
