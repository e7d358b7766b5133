#!/usr/bin/env bash
# The VTK peer comparison of issues 7 and 13 in one command: makes a Python venv with VTK from PyPI outside the
# repository (once; needs network then), then runs the benchmark's "vtk" study, which times Tiger DVR and VTK's
# GPU and fixed-point CPU mappers on the same volume, TF and camera at equal error and reports the ratios.
#   bench/peer_vtk.sh [--quick] [--out DIR]        venv: $TIGER_VTK_VENV, default /tmp/vtkvenv
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${TIGER_VTK_VENV:-/tmp/vtkvenv}"
if ! "$VENV/bin/python" -c "import vtk, numpy" 2>/dev/null; then
  echo "peer_vtk: installing VTK 9.7 and numpy from PyPI into $VENV" >&2
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q "vtk>=9.7,<9.8" numpy
fi
export TIGER_VTK_PYTHON="$VENV/bin/python"
exec "$ROOT/tiger" bench --study vtk "$@"
