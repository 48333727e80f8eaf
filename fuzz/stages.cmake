# Fuzz targets of the stage libraries' parsers (included by fuzz/CMakeLists.txt).
ccvfh_fuzz_target(fuzz_predictions predictions_fuzz.cpp ccvfh_grasp)
ccvfh_fuzz_target(fuzz_robot robot_fuzz.cpp ccvfh_grasp)
ccvfh_fuzz_target(fuzz_model model_fuzz.cpp ccvfh_learn)
# The model text is parsed in libccvfh_learn_opencv.so (learn/model_reader_module.hpp).
ccvfh_needs_modules(fuzz_model)
ccvfh_fuzz_target(fuzz_describe describe_fuzz.cpp ccvfh_describe)
