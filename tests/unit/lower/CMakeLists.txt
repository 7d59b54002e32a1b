naut_gtest(test_lower unit SOURCES lower_test.cpp DEPS naut_lower)
