add_library(rigscope_sphere_checks STATIC sphere_checks.cpp sphere_checks.h)
target_link_libraries(rigscope_sphere_checks PUBLIC rigscope_core PRIVATE rigscope_warnings)
set_target_properties(rigscope_sphere_checks PROPERTIES AUTOMOC OFF)

rigscope_add_test(NAME test_bounds_sphere SOURCES test_bounding_sphere.cpp LIBS rigscope_sphere_checks)
rigscope_add_test(NAME test_bounds_skinned SOURCES test_skinned_bounds.cpp
                  LIBS rigscope_sphere_checks rigscope_random_rig)
