#!/usr/bin/env bash
# Installs what is missing, then configures and builds ccvfh in ./build (Release).
# Extra arguments go to cmake's configure step, e.g. scripts/build.sh -DCCVFH_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${CCVFH_BUILD_DIR:-build}
source scripts/lib/cmake_generator.sh
# shellcheck disable=SC2046  # the generator is two words or none
cmake -S . -B "$build_dir" $(cmake_generator "$build_dir") -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
