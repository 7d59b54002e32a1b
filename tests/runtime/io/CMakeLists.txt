# Tests of the runtime's I/O (nrt::io): round trips, external readers, malformed input, atomicity;
# the output schedule and the progress/summary formatting (runtime/src internals).
naut_gtest(test_rt_io unit
  SOURCES io_roundtrip_test.cpp io_external_test.cpp io_malformed_test.cpp io_atomic_test.cpp
          output_clock_test.cpp progress_test.cpp
  DEPS nrt pugixml::pugixml nrt_hdf5_api)  # the external checks read .h5 with libhdf5
target_include_directories(test_rt_io PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
