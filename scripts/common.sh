# Shared by the README commands: Debian packages for each of the two builds,
# and how each build tree is configured and built. Sourced, not run.
set -euo pipefail
VI_SOURCE_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VI_BUILD_DIR="${VI_BUILD_DIR:-$VI_SOURCE_DIR/build}"
VI_PARAVIEW_BUILD_DIR="${VI_PARAVIEW_BUILD_DIR:-$VI_SOURCE_DIR/build-paraview}"
VI_JOBS="${VI_JOBS:-$(nproc)}"

VI_COMMON_PACKAGES="cmake g++ make ccache libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev xvfb xauth"
# python3-vtk9 and python3-paraview both install `vtkmodules` and conflict:
# each build installs its own, and apt swaps them.
VI_VTK_PACKAGES="$VI_COMMON_PACKAGES libvtk9-dev python3-vtk9 vtk9 libgtest-dev libgmock-dev libbenchmark-dev python3-pytest tetgen python3-distributed python3-matplotlib openfoam gmsh"
VI_PARAVIEW_PACKAGES="$VI_COMMON_PACKAGES paraview paraview-dev python3-paraview"

vi_sudo() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# Installs the given Debian packages that are not installed yet.
vi_install_packages() {
  local missing=()
  for package in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "== installing: ${missing[*]}"
    vi_sudo apt-get update -qq
    vi_sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

vi_build_vtk() {
  # shellcheck disable=SC2086
  vi_install_packages $VI_VTK_PACKAGES
  cmake -S "$VI_SOURCE_DIR" -B "$VI_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$VI_BUILD_DIR" -j "$VI_JOBS"
}

vi_build_paraview() {
  # shellcheck disable=SC2086
  vi_install_packages $VI_PARAVIEW_PACKAGES
  cmake -S "$VI_SOURCE_DIR" -B "$VI_PARAVIEW_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DVI_BUILD_PARAVIEW_PLUGIN=ON >/dev/null
  cmake --build "$VI_PARAVIEW_BUILD_DIR" -j "$VI_JOBS"
}

# The package's directory in the build tree (VTK's default destination,
# which CMake writes down when it configures).
vi_python_path() {
  cat "$VI_BUILD_DIR/python-path.txt"
}
