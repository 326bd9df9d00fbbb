# The MCAP writer (src/mcap): record bytes, CRCs, a whole file read back record by record.
garcia_add_test(mcap_tests
  SOURCES writer_test.cc
  LIBS garcia_mcap PkgConfig::ZSTD)
