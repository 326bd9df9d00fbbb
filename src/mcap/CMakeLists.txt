# garcia_mcap: an MCAP file writer (records, CRC-32, chunks, summary), written against the
# public specification; zstd chunk compression through Debian's libzstd (libzstd-dev).
add_library(garcia_mcap
  compression.cc
  crc32.cc
  records.cc
  writer.cc
)
target_include_directories(garcia_mcap PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_mcap PRIVATE PkgConfig::ZSTD garcia_warnings)
