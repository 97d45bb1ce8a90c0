#!/usr/bin/env bash
# Builds agarre (release preset) and runs the main job. Until the grasp mission exists, that
# is the primary-perception example of the vision package: render a synthetic stereo
# sequence of a moving plate with a hole (tasks/make_stereo_sequence.xml), then run the
# perception of both cameras on it with active sensing and write the annotated side-by-side
# video (tasks/perception_stereo_sequence.xml). Results go to out/ in the source root.
# Extra arguments go to the second `agarre run` (e.g. --cycles 30).
# The framework-only demo task is `build/release/bin/agarre run tasks/demo.xml`.
set -euo pipefail
cd "$(dirname "$0")/.."

cmake --preset release
cmake --build --preset release
rm -rf out/stereo_sequence out/perception
build/release/bin/agarre run tasks/make_stereo_sequence.xml
build/release/bin/agarre run tasks/perception_stereo_sequence.xml "$@"
echo
echo "annotated video:  $(pwd)/out/perception/stereo.avi"
echo "annotated frames: $(pwd)/out/perception/frames/frame_*.png"
echo "input sequence:   $(pwd)/out/stereo_sequence/{left,right}/"
