#!/usr/bin/env bash
# Regenerates plugins/control/data/sim_grasp_landmark.xml, the landmark segment of the default
# grasp mission (tasks/grasp_mission.xml), by the off-line procedure of thesis §6.4.5
# (algorithm 6.1): the simulator renders the template card of thesis figure 6.2 as the stereo
# head sees it with the gripper at the approach height (plugins/mission/data/landmark_scene.xml,
# rendered by plugins/mission/data/landmark_template_task.xml), and agarre-landmark learns the
# segment from the two images. Nothing in the landmark file is typed by hand.
#
#   scripts/make_sim_landmark.sh [BUILD_DIR]      (default: build/release, else build)
#
# Needs a build with the sim, vision and control packages (agarre, agarre-landmark, the sim and
# vision plugins). Keeps the rendered images in out/landmark/ for inspection.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-}
if [[ -z "$build" ]]; then
  for candidate in "$root/build/release" "$root/build"; do
    if [[ -x "$candidate/bin/agarre" ]]; then build=$candidate; break; fi
  done
fi
if [[ -z "$build" || ! -x "$build/bin/agarre" || ! -x "$build/bin/agarre-landmark" ]]; then
  echo "make_sim_landmark.sh: no build with bin/agarre and bin/agarre-landmark (give the build folder as argument)" >&2
  exit 2
fi

data=$root/plugins/mission/data
images=$root/out/landmark
output=$root/plugins/control/data/sim_grasp_landmark.xml
rm -rf "$images"
mkdir -p "$images"

# Three lock-step cycles: the card settles on the table (it starts there); the last pair is used.
"$build/bin/agarre" run "$data/landmark_template_task.xml" -q \
  --set "sim.scene=$data/landmark_scene.xml" \
  --set "left_writer.folder=$images/left" \
  --set "right_writer.folder=$images/right"

left=$(ls "$images"/left/*.png | tail -n 1)
right=$(ls "$images"/right/*.png | tail -n 1)
"$build/bin/agarre-landmark" --left "$left" --right "$right" --border bottom -o "$output"
echo "make_sim_landmark.sh: wrote $output from $left and $right"
