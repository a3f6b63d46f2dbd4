#!/usr/bin/env bash
# Installs what is missing, then configures and builds (Release) into build/.
#   Utilities/build.sh [extra cmake arguments]
set -euo pipefail
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FCR_BUILD_DIR:-$source_dir/build}"

"$source_dir/Utilities/install-dependencies.sh"
cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" --parallel "$(nproc)"
