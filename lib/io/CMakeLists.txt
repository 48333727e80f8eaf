ccvfh_stage_library(ccvfh_io
  SOURCES atomic_file.cpp cloud_io.cpp content_hash.cpp csv.cpp feature_table.cpp dataset_manifest.cpp json_file.cpp lzf_decompress.cpp pcd_header.cpp
  DEPENDS ccvfh_pcl nlohmann_json::nlohmann_json)
