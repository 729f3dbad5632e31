#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, builds Consumer/ against it
# with find_package(BrickVertex) and runs it, then imports the installed
# Python package from /usr/bin/python3 with nothing of the build tree on the
# path. Arguments: BUILD_DIR WORK_DIR.
set -euo pipefail
build="$1"
work="$2/install-test"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
echo "installed into $work/prefix ($(find "$work/prefix" -type f | wc -l) files)"
cmake -S "$here/Consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; echo "ERROR: find_package(BrickVertex) failed"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" 2>&1 \
  || { cat "$work/build.log"; echo "ERROR: the consumer did not build"; exit 1; }
"$work/consumer/consumer"
init="$(find "$work/prefix" -name __init__.py -path '*/brickvertex/*' | head -1)"
[ -n "$init" ] || { echo "ERROR: no installed brickvertex Python package"; exit 1; }
env -u PYTHONPATH PYTHONPATH="$(dirname "$(dirname "$init")")" \
  LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" /usr/bin/python3 -c "
import vtk, brickvertex
m = brickvertex.vtkBrickVertexVolumeMapper()
assert brickvertex.__file__.startswith('$work/prefix'), brickvertex.__file__
print('installed python package', brickvertex.__file__, m.GetClassName())
"
echo passed
