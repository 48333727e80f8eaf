# libFuzzer targets for every parser the project wrote. Configure with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCCVFH_FUZZ=ON -DCCVFH_SANITIZE=ON
#   cmake --build build-fuzz --target fuzz_pcd && build-fuzz/fuzz/fuzz_pcd fuzz/corpus/pcd -max_total_time=60
# scripts/fuzz.sh does this for all targets. Any crash found becomes a regression test
# (tests/lib/<stage>/ with the input inlined) and its input goes into the corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CCVFH_FUZZ needs clang (CC=clang CXX=clang++)")
endif()

function(ccvfh_fuzz_target name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${CCVFH_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

ccvfh_fuzz_target(fuzz_pcd pcd_fuzz.cpp ccvfh_io)
ccvfh_fuzz_target(fuzz_features_csv features_csv_fuzz.cpp ccvfh_io)
ccvfh_fuzz_target(fuzz_manifest manifest_fuzz.cpp ccvfh_io)
ccvfh_fuzz_target(fuzz_image image_fuzz.cpp ccvfh_io)
include(${CMAKE_CURRENT_SOURCE_DIR}/stages.cmake OPTIONAL)
