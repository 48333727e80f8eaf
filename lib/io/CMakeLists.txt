ccvfh_stage_library(ccvfh_io
  SOURCES atomic_file.cpp camera_intrinsics.cpp cloud_io.cpp file_bytes.cpp jpeg_decoder.cpp png_codec.cpp rgbd_pair.cpp washington_images.cpp washington_frame_files.cpp washington_pcd_writer.cpp scene_box_labels.cpp content_hash.cpp csv.cpp feature_table.cpp dataset_manifest.cpp json_file.cpp pcd_header.cpp optional_module.cpp shard.cpp mapped_file.cpp
  DEPENDS ccvfh_pcl nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG ${LZF_LIBRARY} ${CMAKE_DL_LIBS} Threads::Threads)
target_include_directories(ccvfh_io SYSTEM PRIVATE ${LZF_INCLUDE_DIR} ${XXHASH_INCLUDE_DIR})
ccvfh_unity_group(ccvfh_io libpng png_codec.cpp)
ccvfh_unity_group(ccvfh_io libjpeg jpeg_decoder.cpp)
# loadCloud reads RGB-D pairs, so it calls libpng and libjpeg: tools that never load a cloud skip both.
ccvfh_unity_group(ccvfh_io clouds cloud_io.cpp rgbd_pair.cpp washington_images.cpp)
# The Washington Scenes .mat reader, loaded when a label file is first read (matio_module.hpp).
ccvfh_optional_module(ccvfh_io_matio SOURCES scene_box_labels_matio.cpp matio_entry.cpp DEPENDS ccvfh_io ${MATIO_LIBRARY})
target_include_directories(ccvfh_io_matio SYSTEM PRIVATE ${MATIO_INCLUDE_DIR})
