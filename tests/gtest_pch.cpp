// The source of naut_gtest_pch (tests/CMakeLists.txt), built for its precompiled header only.
