rigscope_add_test(NAME test_common_result SOURCES test_result.cpp)
