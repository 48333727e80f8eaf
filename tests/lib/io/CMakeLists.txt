ccvfh_add_test(io_test
  SOURCES cloud_io_test.cpp feature_table_test.cpp atomic_file_test.cpp content_hash_test.cpp
  DEPENDS ccvfh_io)
