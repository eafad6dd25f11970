# The seed's skeleton utilities (core/mapping/bone_lookup.h).
rigscope_add_test(NAME test_mapping_bone_lookup SOURCES test_bone_lookup.cpp)
