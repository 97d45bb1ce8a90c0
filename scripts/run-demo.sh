#!/usr/bin/env bash
# Builds agarre (release preset) and runs the main job: the default grasp mission in the
# simulator (tasks/grasp_mission.xml). The 6-d.o.f. arm with its stereo head looks at a toy fish
# on the table, pre-positions, searches and tracks a grasp in both rendered images, servoes to the
# target grasp position (4 d.o.f.), closes with the finger contacts, lifts and verifies. Results
# go to out/mission/ in the source root (agarre run --out), then `agarre report` draws the plots
# and the page out/mission/index.html. Extra arguments go to `agarre run` (e.g. --cycles 100).
# Other demos: tasks/perception_stereo_sequence.xml (the perception example), tasks/demo.xml.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset release
cmake --build --preset release
rm -rf out/mission
# The progress line each second: the state, the control law's largest error (px), the object's height (m).
status=0
build/release/bin/agarre run tasks/grasp_mission.xml --out out/mission \
  --show mission/approach/law.max_error_px --show 'truth.object_pose[2]' "$@" || status=$?
echo
# A failed mission leaves its report too: the page says why.
build/release/bin/agarre report out/mission
echo
echo "the run, in one page: $(pwd)/out/mission/index.html"
echo "run report (states, events, outcome): $(pwd)/out/mission/report.json"
echo "time series (tcp, errors, targets, screw, object, contacts, states): $(pwd)/out/mission/series.csv"
echo "annotated stereo video: $(pwd)/out/mission/mission.avi; plots: $(pwd)/out/mission/plots/"
exit "$status"
