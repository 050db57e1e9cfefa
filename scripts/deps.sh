#!/usr/bin/env bash
# Installs the Debian packages frontmesh needs, or says exactly what to install.
#   scripts/deps.sh build   packages to build the library, the command line and the Python module
#   scripts/deps.sh test    the above plus what the test suite uses (GMP, gmsh, meshio, pytest)
#   scripts/deps.sh bench   the above plus the peers of the benchmarks (CGAL) and valgrind
# As root it runs apt-get; otherwise it prints the sudo apt-get line and fails.
set -euo pipefail

build=(cmake ninja-build g++ pkg-config libmuparser-dev libcli11-dev nlohmann-json3-dev libfmt-dev
       libcairo2-dev pybind11-dev python3-dev python3-numpy python3-setuptools python3-wheel python3-pip
       libgtest-dev libgmock-dev)
test=(libgmp-dev python3-pytest python3-meshio python3-gmsh python3-vtk9 python3-dolfinx gmsh clang libclang-rt-14-dev)
bench=(libbenchmark-dev libcgal-dev hyperfine time valgrind)

case "${1:-build}" in
  build) wanted=("${build[@]}") ;;
  test) wanted=("${build[@]}" "${test[@]}") ;;
  bench) wanted=("${build[@]}" "${test[@]}" "${bench[@]}") ;;
  *) echo "usage: $0 build|test|bench" >&2; exit 2 ;;
esac

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "frontmesh needs these Debian packages; install them with:" >&2
  echo "  sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
