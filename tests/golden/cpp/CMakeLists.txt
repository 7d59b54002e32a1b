# Golden C++: every cases/*.ntl here and every examples/**/*.ntl (found when the test runs) is
# compiled to C++ and compared with expected/*.cpp.expected. NAUT_UPDATE_GOLDEN=1 rewrites the expectations.
naut_gtest(test_golden_cpp golden SOURCES golden_cpp_test.cpp DEPS naut_driver)
