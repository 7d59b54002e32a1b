# Tests of the runtime's I/O (nrt::io): round trips, external readers, malformed input, atomicity.
naut_gtest(test_rt_io unit
  SOURCES io_roundtrip_test.cpp io_external_test.cpp io_malformed_test.cpp io_atomic_test.cpp
  DEPS nrt pugixml::pugixml)
