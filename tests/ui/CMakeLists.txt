# Qt Widgets side: models (wrapped in QAbstractItemModelTester), undo commands, the document and its
# unsaved-edits guard, and the viewport rendering the sample (needs a GL context: GUI tests run under
# xvfb-run with Mesa).
rigscope_add_test(NAME test_ui_bone_mapping_model SOURCES test_bone_mapping_model.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_commands SOURCES test_commands.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_document SOURCES test_document.cpp ui_test_rig.h ui_test_window.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_panels SOURCES test_panels.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_mapping_workbench SOURCES test_mapping_workbench.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_window_actions SOURCES test_window_actions.cpp ui_test_rig.h ui_test_window.h fake_user_interaction.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_camera SOURCES test_camera.cpp GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_viewport SOURCES test_viewport.cpp ui_test_rig.h GUI LIBS rigscope_ui)
# The viewport test saves its frame here for inspection.
target_compile_definitions(test_ui_viewport PRIVATE RIGSCOPE_UI_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}")
rigscope_add_test(NAME test_ui_stall_detector SOURCES test_stall_detector.cpp GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_mapping_transfer SOURCES test_mapping_transfer.cpp fake_user_interaction.h GUI
                  LIBS rigscope_ui TinyGLTF::TinyGLTF)
target_include_directories(test_ui_mapping_transfer SYSTEM PRIVATE /usr/include/stb)
rigscope_add_test(NAME test_ui_second_tier_table SOURCES test_second_tier_table.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_bounds_qa SOURCES test_bounds_qa.cpp fake_user_interaction.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_reduction_preview SOURCES test_reduction_preview.cpp fake_user_interaction.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_viewport_views SOURCES test_viewport_views.cpp ui_test_rig.h ui_test_window.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_animation_transport SOURCES test_animation_transport.cpp ui_test_rig.h GUI LIBS rigscope_ui)
rigscope_add_test(NAME test_ui_reload SOURCES test_reload.cpp fake_user_interaction.h GUI LIBS rigscope_ui)
# Golden screenshots of the sample (tests/ui/golden); RIGSCOPE_UPDATE_GOLDEN=1 rewrites them.
rigscope_add_test(NAME test_ui_golden_screenshots SOURCES test_golden_screenshots.cpp GUI LIBS rigscope_ui)
target_compile_definitions(test_ui_golden_screenshots PRIVATE RIGSCOPE_UI_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}")
rigscope_add_test(NAME test_ui_printable_names SOURCES test_printable_names.cpp ui_test_rig.h GUI LIBS rigscope_ui)
