#!/usr/bin/env bash
# The main job on the bundled default scene: install what is missing, build (Release), build the
# face cluster hierarchy of the Stanford bunny and render its clusters.
# Writes out/bunny_clusters.vtp (mesh + hierarchy, open in ParaView) and out/bunny_clusters.png.
set -euo pipefail
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FCR_BUILD_DIR:-$source_dir/build}"
"$source_dir/Utilities/build.sh"

# Rendering needs an X server; without a display, xvfb-run provides one.
run_with_display() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a "$@"; fi
}
mkdir -p "$source_dir/out"
PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" run_with_display /usr/bin/python3 -m fcr hierarchy \
  "$source_dir/Data/bunny.vtp" -o "$source_dir/out/bunny_clusters.vtp" \
  --png "$source_dir/out/bunny_clusters.png" --clusters 100
