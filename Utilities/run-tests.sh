#!/usr/bin/env bash
# Every test: install what is missing, build (Release), run ctest under Xvfb (for the pictures).
set -euo pipefail
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FCR_BUILD_DIR:-$source_dir/build}"
"$source_dir/Utilities/build.sh"
cd "$build_dir"
# -noreset: Xvfb otherwise resets when its last client leaves, and a test opening its next window
# in that moment fails with "bad X server connection".
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure --timeout 600 "$@"
