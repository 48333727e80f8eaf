add_executable(learn_bench learn_bench.cpp)
target_compile_options(learn_bench PRIVATE ${CCVFH_WARNINGS})
target_link_libraries(learn_bench PRIVATE ccvfh_learn_train ccvfh_io)
