# hw_emulators/trace: MCAP traces of the DDS bus.
#   ajar_mcap          MCAP writer/reader (no DDS): chunks, zstd/lz4, CRC, indexes, recovery
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

add_library(ajar_mcap STATIC
  src/crc32.cpp
  src/byte_io.cpp
  src/records_io.cpp
  src/compression.cpp
  src/mcap_writer.cpp
  src/reader_common.cpp
  src/reader_scan.cpp
  src/mcap_reader.cpp
  src/message_cursor.cpp
  src/mcap_check.cpp)
target_include_directories(ajar_mcap PUBLIC include)
target_link_libraries(ajar_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)
