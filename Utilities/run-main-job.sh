#!/usr/bin/env bash
# The main job on the bundled scenes: install what is missing, build (Release), then
# - light the published Cornell box (hierarchy and radiosity solve): out/cornell_box_radiosity.vtp
#   (cell Radiosity and Irradiance, open in ParaView), out/cornell_box_elements.vtp (the transport
#   elements of the solution) and their pictures out/cornell_box_radiosity.png, out/cornell_box_elements.png;
#   and the whole job in one command (hierarchy, solve, vtkRadiosityToPoints): the vertex-smoothed
#   result out/cornell_box_points.vtp, with vertex colours as .ply and .glb (binary glTF), and .png;
# - cluster the Stanford bunny: out/bunny_clusters.vtp and out/bunny_clusters.png.
set -euo pipefail
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FCR_BUILD_DIR:-$source_dir/build}"
"$source_dir/Utilities/build.sh"

# Rendering needs an X server; without a display, xvfb-run provides one.
run_with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; fi
}
mkdir -p "$source_dir/out"
PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" run_with_display /usr/bin/python3 -m fcr hierarchy \
  "$source_dir/Data/bunny.vtp" -o "$source_dir/out/bunny_clusters.vtp" \
  --png "$source_dir/out/bunny_clusters.png" --clusters 100
PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" run_with_display /usr/bin/python3 -m fcr solve \
  "$source_dir/Data/cornell_box.vtp" -o "$source_dir/out/cornell_box_radiosity.vtp" \
  --elements "$source_dir/out/cornell_box_elements.vtp" \
  --png "$source_dir/out/cornell_box_radiosity.png" --elements-png "$source_dir/out/cornell_box_elements.png"
PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" run_with_display /usr/bin/python3 -m fcr solve \
  "$source_dir/Data/cornell_box.vtp" -o "$source_dir/out/cornell_box_points"
