# Test tree mirrors the source tree: tests/lib/<stage>/ for the library, tests/tools/ for the
# command-line tests that run the real binaries on generated files.
include(GoogleTest)

add_library(ccvfh_test_support STATIC support/test_support.cpp)
target_include_directories(ccvfh_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ccvfh_test_support PUBLIC GTest::gtest ccvfh_io)
target_compile_definitions(ccvfh_test_support PUBLIC
  CCVFH_TOOL_DIR="${PROJECT_BINARY_DIR}/bin"
  CCVFH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CCVFH_SHARED_REAL_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")

# ccvfh_add_test(NAME SOURCES a.cpp ... DEPENDS libs... [TOOLS ccvfh-x ...] [COST N])
# COST: ctest starts tests of a higher cost first; a fresh clone has no timings of its own, so the
# long tests (the pipelines, the Slurm cluster) would otherwise run last, alone on the machine.
function(ccvfh_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;DEPENDS;TOOLS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support/module_environment.cpp)
  ccvfh_sanitizer_options(${name})
  target_compile_options(${name} PRIVATE ${CCVFH_WARNINGS} ${CCVFH_TOOL_OPTIMISATION})
  target_link_libraries(${name} PRIVATE ccvfh_test_support GTest::gtest_main ${ARG_DEPENDS})
  ccvfh_needs_modules(${name})
  if(ARG_TOOLS)
    add_dependencies(${name} ${ARG_TOOLS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${ARG_COST})
endfunction()

foreach(stage IN LISTS CCVFH_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/${stage}/CMakeLists.txt)
    add_subdirectory(lib/${stage})
  endif()
endforeach()
file(GLOB tool_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
foreach(dir IN LISTS tool_test_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
