add_library(ccvfh_tool_support STATIC tool_runner.cpp progress_bar.cpp parse_watchdog.cpp output_file.cpp rgbd_input_options.cpp)
target_include_directories(ccvfh_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(ccvfh_tool_support PRIVATE ${CCVFH_WARNINGS} ${CCVFH_TOOL_OPTIMISATION})
target_compile_definitions(ccvfh_tool_support PRIVATE CCVFH_VERSION="${PROJECT_VERSION}")
# spdlog and fmt compiled into the tools (their header-only forms) instead of loaded at each start:
# two shared libraries fewer to map and relocate for every process of a chain.
add_library(ccvfh_spdlog INTERFACE)
target_compile_definitions(ccvfh_spdlog INTERFACE SPDLOG_FMT_EXTERNAL)
target_include_directories(ccvfh_spdlog INTERFACE $<TARGET_PROPERTY:spdlog::spdlog_header_only,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(ccvfh_spdlog INTERFACE fmt::fmt-header-only Threads::Threads)
target_link_libraries(ccvfh_tool_support PUBLIC ccvfh_io CLI11::CLI11 ccvfh_spdlog)
# Only the tools that read scenes call rgbd_input_options, which brings lib/io's image readers.
set_target_properties(ccvfh_tool_support PROPERTIES UNITY_BUILD_MODE GROUP)
set_source_files_properties(tool_runner.cpp progress_bar.cpp parse_watchdog.cpp output_file.cpp PROPERTIES UNITY_GROUP plain)
