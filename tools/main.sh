#!/usr/bin/env bash
# The main job on its default case: level ice against the JZ20-2 cone
# (paper §5.1; cases/jz20-2-cone), its ice-load summary beside the
# measurement and ISO 19906, and its plots. Installs and builds as needed.
# Another case: bash tools/main.sh cases/lab-uniaxial/case.prm
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/tools/build.sh"
cd "$root"
case="${1:-cases/jz20-2-cone/case.prm}"
./build/floe run "$case"
out=$(grep -E "^\s*set Directory" "$case" | sed 's/.*=\s*//')
py=/usr/bin/python3; [ -x "$py" ] || py=python3
if [ -f "$out/ice_load_analysis.json" ]; then
  "$py" tools/plot_ice_load.py "$out"
elif [ -f "$out/curve.csv" ]; then
  "$py" tools/plot_lab.py "$out"
fi
