#!/usr/bin/env bash
# Installs exactly the Debian 12 packages the build and tests need, and nothing when they are
# all there already (safe to run any number of times). Needs root or sudo for apt-get.
#   scripts/install-deps.sh            build + tests + benchmarks
#   scripts/install-deps.sh --fuzz     also clang/libFuzzer for the fuzz targets
#   scripts/install-deps.sh --slurm    also Slurm and munge, for the single-node cluster test
#                                      (tests/scripts/slurm_table1_test.sh, docs/scale-out.md)
set -euo pipefail

packages=(
  cmake g++ make ninja-build
  libpcl-dev                    # PCL 1.13 (pulls Eigen, FLANN, Boost, VTK headers it includes)
  libeigen3-dev libboost-dev      # Boost.Geometry (segment footprints), header-only
  libopencv-core-dev libopencv-imgproc-dev libopencv-ml-dev
  libcli11-dev nlohmann-json3-dev libspdlog-dev
  libpng-dev libjpeg62-turbo-dev libmatio-dev   # RGB-D pairs (PNG/JPEG) and Washington Scenes .mat labels
  liblzf-dev                                    # PCD binary_compressed
  libxxhash-dev                                 # XXH3: the model cache's check of model.yml
  libgtest-dev libbenchmark-dev
  liborocos-kdl-dev             # KDL: IK baseline in bench/grasp and FK cross-check in tests/lib/grasp
)
for option in "$@"; do
  case $option in
    --fuzz) packages+=(clang libclang-rt-dev) ;;
    --slurm) packages+=(slurm-wlm munge) ;;
    --open3d) packages+=(python3-open3d) ;;  # bench/segment/compare.sh's Open3D rows
    *) echo "install-deps: unknown option $option (--fuzz, --slurm, --open3d)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
