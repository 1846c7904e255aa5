# Recordings: an MCAP writer and reader from the specification (zstd chunks, zlib CRCs), no DDS.
find_package(zstd REQUIRED)
find_package(ZLIB REQUIRED)
snake_dc_add_library(bag
  SOURCES src/mcap_writer.cpp src/mcap_reader.cpp
  PRIVATE_LIBS zstd::libzstd_shared ZLIB::ZLIB)
