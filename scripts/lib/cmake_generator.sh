# Sourced by the build scripts. cmake_generator BUILD_DIR: "-G Ninja" for a new build folder when
# ninja is installed (scripts/install-deps.sh installs it): on 2 cores it builds the tools in
# 6 min 16 s where Makefiles take 8 min 3 s (docs/conventions.md, "Building"). A folder configured
# before keeps its generator, which cmake could not change anyway.
cmake_generator() {
  [[ -f $1/CMakeCache.txt ]] || ! command -v ninja >/dev/null || echo "-G Ninja"
}
