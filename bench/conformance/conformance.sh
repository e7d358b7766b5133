#!/usr/bin/env bash
# Conformance against the field's readers (issue 17): every test data file that nibabel, pydicom (with the
# pylibjpeg decoders that install) and pynrrd ship, read by `./tiger info` and by the package's reader, compared.
# Makes a venv outside the repository (once; needs the package index then), builds Tiger once, and calls the JVM
# directly (as ./tiger does) for each file, one at a time, each bounded by 60 s.
#   bench/conformance/conformance.sh [OUT]    OUT: default results/conformance; venv: $TIGER_CONFORMANCE_VENV
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
VENV="${TIGER_CONFORMANCE_VENV:-${TMPDIR:-/tmp}/tiger-conformance-venv}"
OUT="${1:-$ROOT/results/conformance}"
if ! "$VENV/bin/python" -c "import nibabel, pydicom, nrrd, numpy" 2>/dev/null; then
  echo "conformance: installing nibabel, pydicom, pynrrd into $VENV" >&2
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q nibabel pydicom pynrrd numpy
  for decoder in pylibjpeg pylibjpeg-libjpeg pylibjpeg-openjpeg pylibjpeg-rle; do
    "$VENV/bin/pip" install -q "$decoder" || echo "conformance: $decoder did not install; its syntaxes go undecoded" >&2
  done
fi
"$VENV/bin/pip" list 2>/dev/null | grep -Ei '^(nibabel|pydicom|pynrrd|pylibjpeg|numpy)' >&2 || true
cd "$ROOT"
BUILD="${TIGER_BUILD:-target}"
mvn -q -B -Dtiger.build="$BUILD" compile >&2
touch "$BUILD/runtime.classpath"
exec "$VENV/bin/python" "$ROOT/bench/conformance/conformance.py" --out "$OUT" -- \
  java -Xmx2g -XX:TieredStopAtLevel=1 -Dtiger.shared="$ROOT/../shared" \
  -cp "$ROOT/$BUILD/classes:$(cat "$BUILD/runtime.classpath")" tiger.cli.Main
