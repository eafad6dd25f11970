add_library(rigscope_evaluation_rigs STATIC evaluation_rigs.cpp evaluation_rigs.h)
target_link_libraries(rigscope_evaluation_rigs PUBLIC rigscope_random_rig PRIVATE rigscope_warnings)
set_target_properties(rigscope_evaluation_rigs PROPERTIES AUTOMOC OFF)

rigscope_add_test(NAME test_evaluation_frame SOURCES test_frame_evaluator.cpp
                  LIBS rigscope_sphere_checks rigscope_evaluation_rigs)
rigscope_add_test(NAME test_evaluation_clip_bounds SOURCES test_clip_bounds.cpp
                  LIBS rigscope_sphere_checks rigscope_evaluation_rigs)
rigscope_add_test(NAME test_evaluation_golden SOURCES test_evaluation_golden.cpp)
rigscope_add_test(NAME test_evaluation_bind_pose_check SOURCES test_bind_pose_check.cpp LIBS rigscope_evaluation_rigs)
rigscope_add_test(NAME test_evaluation_clip_series SOURCES test_clip_series.cpp LIBS rigscope_evaluation_rigs)
rigscope_add_test(NAME test_evaluation_pose_comparison SOURCES test_pose_comparison.cpp LIBS rigscope_evaluation_rigs)
rigscope_add_test(NAME test_evaluation_helper_joints SOURCES test_helper_joints.cpp chain_rig.h)
rigscope_add_test(NAME test_evaluation_joint_framing SOURCES test_joint_framing.cpp chain_rig.h)
