#!/usr/bin/env bash
# Runs every test: the C++ core's GoogleTest suite, a program built against the
# installed core with find_package, and pytest (Python API, CLI, pymeshlab filters,
# the MeshLab plugin in real meshlabserver). Needs .ci/install.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${LASTRESORT_JOBS:-2}"

echo "== C++ core and MeshLab plugin: build and GoogleTest"
# The MeshLab SDK (Debian's meshlab + its source package headers), prepared by .ci/install.sh.
sdk="$(bash .ci/meshlab_sdk.sh 2>/dev/null | tail -n1)"
cmake -S . -B build/core -G Ninja -DCMAKE_BUILD_TYPE=Release -DLASTRESORT_BUILD_PYTHON=OFF \
  -DLASTRESORT_BUILD_MESHLAB=ON -DMESHLAB_SDK_DIR="$sdk" \
  -DCMAKE_INSTALL_PREFIX="$PWD/build/prefix" >/dev/null
cmake --build build/core -j "$jobs"
(cd build/core && ctest --output-on-failure -j "$jobs")

echo "== C++ core: install, then find_package(lastresort) from an outside program"
cmake --install build/core >/dev/null
cmake -S examples/find_package -B build/find_package -G Ninja -DCMAKE_PREFIX_PATH="$PWD/build/prefix" >/dev/null
cmake --build build/find_package
build/find_package/tetrahedralize_cube

echo "== Python: pytest (API, CLI, pymeshlab filters, README, MeshLab plugin in meshlabserver)"
# The MeshLab tests must run here, not skip: the plugin was built above.
LASTRESORT_REQUIRE_MESHLAB=1 .venv/bin/python -m pytest -q "$@"
