naut_gtest(test_driver unit SOURCES driver_test.cpp DEPS naut_driver)
