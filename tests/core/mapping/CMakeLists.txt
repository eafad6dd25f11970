# core/mapping: the taxonomy, name normalisation and vocabulary, the seed-compatible mapper, and the smart
# mapper on the benchmark rigs (rigs/*.rig, shared with tests/benchmarks/mapping) and the real characters.
rigscope_add_test(NAME test_mapping_taxonomy SOURCES test_mapping_taxonomy.cpp)
rigscope_add_test(NAME test_mapping_meep SOURCES test_mapping_meep.cpp)
rigscope_add_test(NAME test_mapping_names SOURCES test_mapping_names.cpp)
rigscope_add_test(NAME test_mapping_smart SOURCES test_mapping_smart.cpp benchmark_rig.cpp benchmark_rig.h)
rigscope_add_test(NAME test_mapping_second_tier SOURCES test_mapping_second_tier.cpp benchmark_rig.cpp benchmark_rig.h)
rigscope_add_test(NAME test_mapping_human_bones SOURCES test_mapping_human_bones.cpp)
rigscope_add_test(NAME test_mapping_checks SOURCES test_mapping_checks.cpp)
rigscope_add_test(NAME test_mapping_real_characters SOURCES test_mapping_real_characters.cpp)

# The bone lookups (owned with the profiles) keep their own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bone_lookup/CMakeLists.txt)
  add_subdirectory(bone_lookup)
endif()
rigscope_add_test(NAME test_mapping_hand_edit_transfer SOURCES test_hand_edit_transfer.cpp)
rigscope_add_test(NAME test_mapping_mirror SOURCES test_mapping_mirror.cpp)
