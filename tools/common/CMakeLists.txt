add_library(ccvfh_tool_support STATIC tool_runner.cpp progress_bar.cpp parse_watchdog.cpp output_file.cpp rgbd_input_options.cpp)
target_include_directories(ccvfh_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(ccvfh_tool_support PRIVATE ${CCVFH_WARNINGS} ${CCVFH_TOOL_OPTIMISATION})
target_compile_definitions(ccvfh_tool_support PRIVATE CCVFH_VERSION="${PROJECT_VERSION}")
target_link_libraries(ccvfh_tool_support PUBLIC ccvfh_io CLI11::CLI11 spdlog::spdlog)
# Only the tools that read scenes call rgbd_input_options, which brings lib/io's image readers.
set_target_properties(ccvfh_tool_support PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(tool_runner.cpp progress_bar.cpp parse_watchdog.cpp output_file.cpp PROPERTIES UNITY_GROUP plain)
