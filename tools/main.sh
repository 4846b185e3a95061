#!/usr/bin/env bash
# The main job on its default case: the virtual uniaxial compression test
# (paper §3.2) with its stress-strain plot. Installs and builds as needed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
cd "$root"
case="${1:-cases/lab-uniaxial/case.prm}"
./build/floe run "$case"
out=$(grep -E "^\s*set Directory" "$case" | sed 's/.*=\s*//')
py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" tools/plot_lab.py "$out"
