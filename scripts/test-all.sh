#!/usr/bin/env bash
# Every test of both build trees: the VTK module with its Python package
# (C++ and Python tests), then the ParaView plugin (pvbatch tests). The two
# need conflicting Debian packages, which this installs in turn.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

passed=0
failed=0
run_ctest() {
  local build_dir="$1" log
  log="$(mktemp)"
  set +e
  ctest --test-dir "$build_dir" --output-on-failure -j "$VI_JOBS" 2>&1 | tee "$log"
  set -e
  local line total bad
  line="$(grep -E 'tests passed, [0-9]+ tests failed out of [0-9]+' "$log" | tail -n 1)"
  if [ -z "$line" ]; then
    echo "ctest in $build_dir printed no summary"
    failed=$((failed + 1))
  else
    bad="$(echo "$line" | sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/')"
    total="$(echo "$line" | sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2/')"
    passed=$((passed + total - bad))
    failed=$((failed + bad))
  fi
  rm -f "$log"
}

echo "== VTK module, Python package: build and test"
vi_build_vtk
run_ctest "$VI_BUILD_DIR"

echo "== ParaView plugin: build and test"
vi_build_paraview
run_ctest "$VI_PARAVIEW_BUILD_DIR"

echo
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
