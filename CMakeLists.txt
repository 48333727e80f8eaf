cmake_minimum_required(VERSION 3.25)
project(ccvfh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CCVFH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CCVFH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CCVFH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CCVFH_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Most of a translation unit's time is spent parsing PCL, Eigen, nlohmann-json, spdlog and CLI11,
# and instantiating the same json templates again; compiling each target's sources in batches
# (CMake's unity build) does that once per batch. docs/conventions.md "Build" has the measurement.
# Names at file scope must then be unique within a target. OFF compiles file by file.
option(CCVFH_UNITY_BUILD "Compile each target's sources in batches (CMake unity build)" ON)
set(CMAKE_UNITY_BUILD ${CCVFH_UNITY_BUILD})

# Warnings are errors only in our own targets; PCL/VTK headers are included as SYSTEM.
set(CCVFH_WARNINGS -Wall -Wextra)
if(CCVFH_SANITIZE)
  # AddressSanitizer's documentation asks for -O1 or higher; instrumented -O3 code takes far longer
  # to compile, for the same checks.
  string(REPLACE "-O3" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen turns EIGEN_MALLOC_ALREADY_ALIGNED off under __SANITIZE_ADDRESS__ (Memory.h), changing how
  # aligned_free finds a block; Debian's PCL was built with it on, so Eigen objects allocated inside
  # PCL were freed by reading 8 bytes before them (ASan heap-buffer-overflow). Keep PCL's ABI.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> once ASan instruments it
  # (the same code is warning-free without the sanitizer); keep the sanitizer log readable.
  list(APPEND CCVFH_WARNINGS -Wno-maybe-uninitialized)
endif()
# Never -ffast-math: the Washington clouds pack colour into subnormal floats (see lib/io).

# Debian's PCL is built as C++14 (PCLConfig.cmake: cxx_std_14), where EIGEN_MAKE_ALIGNED_OPERATOR_NEW
# gives PCL's classes their own operator new/delete (Eigen's aligned_malloc/free). Under C++17 Eigen
# leaves the macro empty, so code compiled here freed objects that PCL had allocated with the global
# delete (and template instances shared with PCL, such as shared_ptr deleters, did the same inside
# PCL): harmless with glibc, but an ODR mismatch that ASan reports as alloc-dealloc-mismatch. Keep
# PCL's C++14 layout of those operators everywhere.
add_compile_definitions(EIGEN_HAS_CXX17_OVERALIGN=0)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's VTK 9 (pulled in by PCL's config) exports VTK::mpi, whose link interface names
# MPI::MPI_C; without an MPI -dev package the generate step fails. Nothing here links VTK::mpi,
# so an empty stand-in is enough and spares installing MPI.
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search sample_consensus segmentation filters features)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCVModules REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# Debian's libmatio-dev ships a pkg-config file but no CMake config.
find_path(MATIO_INCLUDE_DIR matio.h REQUIRED)
find_library(MATIO_LIBRARY NAMES matio REQUIRED)
# PCD "binary_compressed" is LZF; Debian's liblzf-dev has neither a CMake config nor pkg-config.
find_path(LZF_INCLUDE_DIR liblzf/lzf.h REQUIRED)
find_library(LZF_LIBRARY NAMES lzf REQUIRED)
# xxHash (libxxhash-dev), compiled in from its header (XXH_INLINE_ALL): no library to load.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)

# PCL's config exports include dirs and definitions as variables, not as a target. We link the
# PCL modules we use by name rather than ${PCL_LIBRARIES}, which also drags in VTK, OpenNI and
# libusb. pcl_io is absent: lib/io reads (bounds-checked, see pcd_header.hpp; LZF through liblzf)
# and writes PCD itself. Tests and benchmarks that compare against stock PCL I/O link ccvfh_pcl_io.
add_library(ccvfh_pcl INTERFACE)
target_include_directories(ccvfh_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(ccvfh_pcl INTERFACE
  pcl_common pcl_kdtree pcl_search pcl_octree pcl_sample_consensus pcl_segmentation
  pcl_filters pcl_features FLANN::FLANN)
target_compile_definitions(ccvfh_pcl INTERFACE ${PCL_DEFINITIONS})

add_library(ccvfh_pcl_io INTERFACE)
target_link_libraries(ccvfh_pcl_io INTERFACE ccvfh_pcl pcl_io)

add_library(ccvfh_opencv INTERFACE)
target_link_libraries(ccvfh_opencv INTERFACE OpenCVModules::opencv)

# Helper: declare one library stage.  Every stage lives in lib/<stage>/ and is
# included as <stage>/<header>.hpp.
#
# A stage library is compiled in unity batches by the external library its files call. A tool links
# only the objects of a stage that it calls, and every object brings the shared libraries it calls
# into the tool's start-up: one batch of all a stage's files gave ccvfh-grasp PCL and OpenCV
# (8 libraries became 44, measured before the PCL methods moved into modules). Files not named by ccvfh_unity_group go into the stage's "plain" batch.
function(ccvfh_stage_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD_MODE GROUP)
  set_source_files_properties(${ARG_SOURCES} PROPERTIES UNITY_GROUP plain)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_compile_options(${name} PRIVATE ${CCVFH_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS})
endfunction()

# ccvfh_unity_group(TARGET GROUP SOURCE...): these sources of a stage library call GROUP
# (opencv, libpng, ...) and are batched only with each other. The linkage test
# (tests/tools/linkage) fails when a tool gains libraries because a file sits in the wrong batch.
function(ccvfh_unity_group target group)
  set_source_files_properties(${ARGN} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${group})
endfunction()

# ccvfh_optional_module(NAME SOURCES ... DEPENDS ...): a shared module that a stage loads on first
# use (lib/io/optional_module.hpp), written into bin/ beside the tools. Every executable built here
# depends on the modules and has bin/ on its run path, so benchmarks find them too (test programs
# also set CCVFH_MODULE_DIR: tests/support/module_environment.cpp says why).
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/bin)
function(ccvfh_optional_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${CCVFH_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  # The stage code linked in stays the module's own; only its entry function is looked up.
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set_property(GLOBAL APPEND PROPERTY CCVFH_OPTIONAL_MODULES ${name})
endfunction()

# ccvfh_needs_modules(TARGET): build the optional modules before TARGET can run.
function(ccvfh_needs_modules target)
  get_property(modules GLOBAL PROPERTY CCVFH_OPTIONAL_MODULES)
  if(modules)
    add_dependencies(${target} ${modules})
  endif()
endfunction()

# ccvfh_sanitizer_options(TARGET): the sanitizer runtime's defaults for one executable
# (cmake/sanitizer_default_options.cpp says why); nothing without CCVFH_SANITIZE.
function(ccvfh_sanitizer_options target)
  if(CCVFH_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer_default_options.cpp)
  endif()
endfunction()

# A tool's own code (tools/: options, the command line, the glue between stages) runs once per
# process; every loop over points or rows is in lib/, built with the build type's flags. At -O3 a
# tool's translation unit spends most of its 30 s generating code for CLI11's header-only parser,
# at -O1 17 s; start-up moves by a millisecond or two at most (docs/conventions.md, "Building").
# Debug builds keep -O0. Test programs are the same kind of code (calls, comparisons) and get the
# same flags. Under the sanitizers the instrumented glue at -O1 took twice as long to compile as at
# -O0 (a tool's batch 42 s against 22 s); lib/ keeps -O1 there, where the checks' run time goes.
if(CCVFH_SANITIZE)
  set(CCVFH_TOOL_OPTIMISATION -O0)
else()
  set(CCVFH_TOOL_OPTIMISATION $<$<NOT:$<CONFIG:Debug>>:-O1>)
endif()
# libstdc++ is linked into each tool (-static-libstdc++): loading and relocating libstdc++.so was
# 1.0-1.8 ms of a tool's 10-11 ms start (bench/startup.sh; docs/conventions.md, "Start-up"). Not
# into a tool that links a C++ library at link time (SHARED_LIBSTDCXX: ccvfh-train links OpenCV),
# where two copies would serve one process's symbols; the optional modules load libstdc++.so beside
# a tool's own copy, and the tool exports no symbol for them to bind to. Not under the sanitizers,
# whose runtime must see every operator new.
function(ccvfh_tool name)
  cmake_parse_arguments(ARG "SHARED_LIBSTDCXX" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  ccvfh_sanitizer_options(${name})
  ccvfh_needs_modules(${name})
  target_compile_options(${name} PRIVATE ${CCVFH_WARNINGS} ${CCVFH_TOOL_OPTIMISATION})
  target_link_libraries(${name} PRIVATE ccvfh_tool_support ${ARG_DEPENDS})
  if(NOT ARG_SHARED_LIBSTDCXX AND NOT CCVFH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_link_options(${name} PRIVATE -static-libstdc++)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

set(CCVFH_STAGES io segment describe learn evaluate grasp synth)
foreach(stage IN LISTS CCVFH_STAGES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/lib/${stage}/CMakeLists.txt)
    add_subdirectory(lib/${stage})
  endif()
endforeach()

add_subdirectory(tools/common)
foreach(tool segment describe train eval grasp synth dataset)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/ccvfh-${tool}/CMakeLists.txt)
    add_subdirectory(tools/ccvfh-${tool})
  endif()
endforeach()

if(CCVFH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CCVFH_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(CCVFH_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
