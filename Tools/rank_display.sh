#!/usr/bin/env bash
# Runs one MPI rank's command on that rank's own display: the n-th entry of
# BRICKVERTEX_DISPLAYS (set by Tools/virtual_display.py --displays N).
set -euo pipefail
rank="${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}"
read -r -a displays <<< "${BRICKVERTEX_DISPLAYS:-${DISPLAY:-}}"
if [ "${#displays[@]}" -gt 0 ]; then
  export DISPLAY="${displays[$((rank % ${#displays[@]}))]}"
fi
exec "$@"
