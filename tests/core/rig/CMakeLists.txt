# The rig model's own validation (core/rig).
rigscope_add_test(NAME test_rig_validate SOURCES test_rig_validate.cpp)
rigscope_add_test(NAME test_shared_array SOURCES test_shared_array.cpp)
