#!/usr/bin/env bash
# The main job: sets up (Debian packages, configure, build), puts a virtual
# stent graft into a vessel phantom and writes the surfaces before and after
# and their pictures to out/.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
vi_build_vtk
PYTHONPATH="$(vi_python_path)" xvfb-run -a /usr/bin/python3 \
  "$VI_SOURCE_DIR/Examples/Python/main_job.py" "${1:-$VI_SOURCE_DIR/out}" "${2:-ThoracicAneurysm}"
