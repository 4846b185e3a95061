#!/usr/bin/env bash
# Build floe and run the test suite (every test but the 'slow' label).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure -LE slow -j "${FLOE_JOBS:-$(nproc)}" "$@"
