add_executable(describe_bench describe_bench.cpp)
target_compile_options(describe_bench PRIVATE ${CCVFH_WARNINGS})
target_link_libraries(describe_bench PRIVATE ccvfh_describe ccvfh_segment ccvfh_io ccvfh_pcl Threads::Threads)
target_compile_definitions(describe_bench PRIVATE CCVFH_REAL_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
