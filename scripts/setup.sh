#!/usr/bin/env bash
# freecool set-up on Debian 12: installs the Debian packages freecool needs (only those
# missing, so a second run is quick), then configures and builds in ./build (Release).
#   FREECOOL_BUILD_DIR=dir   build folder (default: build)
#   FREECOOL_CMAKE_ARGS=...  extra CMake options, e.g. "-DFREECOOL_SANITIZE=ON"
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config                    # toolchain
  libopenmpi-dev openmpi-bin                   # MPI (hydro, sweeps)
  libpetsc-real-dev                            # hydro: PETSc 3.18
  libsundials-dev                              # theory, stability: CVODE, KINSOL, ARKODE 6.4
  libhdf5-openmpi-dev                          # results: parallel HDF5 1.10
  libfftw3-dev libeigen3-dev                   # structure factors; eigenvalues
  libboost-dev                                 # Boost.CRC: the checkpoints' CRC-32C
  libtomlplusplus-dev libcli11-dev libfmt-dev  # case files, command line, formatting
  libgtest-dev libexpat1-dev                   # tests (expat parses the XDMF written)
  python3-matplotlib python3-h5py              # report figures (/usr/bin/python3)
  python3-numpy python3-setuptools python3-gsd # the Python package (python/), GSD export
  python3-pytest python3-yaml                  # its tests (pytest, CITATION.cff)
  python3-jsonschema                           # tests: freecool keys --json-schema
  python3-mdanalysis                           # tests: MDAnalysis opens the GSD export
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

build_dir="${FREECOOL_BUILD_DIR:-build}"
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${FREECOOL_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
echo "setup: built $build_dir/apps/freecool"
