#!/usr/bin/env bash
# The main job: sets up (Debian packages, configure, build) and writes a
# checked vessel surface and its picture to out/.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vi_build_vtk
PYTHONPATH="$(vi_python_path)" xvfb-run -a /usr/bin/python3 \
  "$VI_SOURCE_DIR/Examples/Python/main_job.py" "${1:-$VI_SOURCE_DIR/out}" "${2:-ThoracicAneurysm}"
