# GUI tests: QTest in a real window on a real X server (GUIDE §7). With xvfb-run installed
# each test starts its own virtual screen, so it runs the same on a desktop, over ssh and in CI;
# QT_QPA_PLATFORM=offscreen is not used: the tests run on the platform the app runs on, and
# the plan view's offscreen VTK window needs an X server with GLX anyway.
find_program(LOOKOUT_XVFB_RUN xvfb-run)

# lookout_add_gui_test(NAME name SRCS ... LINK ...)
function(lookout_add_gui_test)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;LINK" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LINK} Qt5::Test)
  set_target_properties(${ARG_NAME} PROPERTIES AUTOMOC ON)
  lookout_target_defaults(${ARG_NAME})
  if(LOOKOUT_XVFB_RUN)
    set(launcher ${LOOKOUT_XVFB_RUN} -a -s "-screen 0 1600x1000x24")
  else()
    set(launcher)  # needs $DISPLAY
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${launcher} $<TARGET_FILE:${ARG_NAME}>)
  set_tests_properties(${ARG_NAME} PROPERTIES
    ENVIRONMENT "LOOKOUT_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output"
    TIMEOUT 300 LABELS gui)
endfunction()

lookout_add_gui_test(NAME gui_plan_view_test SRCS plan_view_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_target_table_test SRCS target_table_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_video_view_test SRCS video_view_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_main_window_test SRCS main_window_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_demo_recording_test SRCS demo_recording_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_options_panel_test SRCS options_panel_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_alert_list_test SRCS alert_list_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_alert_display_test SRCS alert_display_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_calibration_wizard_test SRCS calibration_wizard_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_hull_points_wizard_test SRCS hull_points_wizard_test.cc LINK lookout::gui nlohmann_json::nlohmann_json)
lookout_add_gui_test(NAME gui_live_window_test SRCS live_window_test.cc LINK lookout::gui)
lookout_add_gui_test(NAME gui_connect_cameras_dialog_test SRCS connect_cameras_dialog_test.cc LINK lookout::gui)
# Real-time cameras: a test processing flat out beside them starves their threads, and the
# pairing then drops images the live tests count on.
set_tests_properties(gui_live_window_test gui_connect_cameras_dialog_test PROPERTIES RUN_SERIAL TRUE)
# These generate the demo recording into test-output the first time and read it after: one at
# a time, or one reads what the other is still writing.
set_tests_properties(gui_main_window_test gui_alert_display_test gui_demo_recording_test
                     PROPERTIES RESOURCE_LOCK demo_recording)
