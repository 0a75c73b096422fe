# lookout_gui: the Qt Widgets + VTK front end on top of lookout_core (GUIDE §1, §4).
lookout_add_library(NAME lookout_gui ALIAS lookout::gui
  SRCS
    alert_list.cc
    alert_list_model.cc
    alert_marks.cc
    alert_sound.cc
    alert_symbols.cc
    application.cc
    camera_probe.cc
    calibration/calibration_format.cc
    calibration/calibration_inputs.cc
    calibration/camera_pair_wizard.cc
    calibration/click_image_view.cc
    calibration/coverage_view.cc
    calibration/hull_click_page.cc
    calibration/hull_points_wizard.cc
    calibration/hull_track_page.cc
    calibration/hull_wizard_state.cc
    calibration/intrinsics_page.cc
    calibration/line_plot.cc
    calibration/point_table.cc
    calibration/points_page.cc
    calibration/rig_result_page.cc
    calibration/source_page.cc
    connect_cameras_dialog.cc
    demo_recording.cc
    display_colors.cc
    display_format.cc
    event_loop_probe.cc
    glx_probe.cc
    dispose_later.h
    image_convert.cc
    live_alert_log.cc
    live_bar.cc
    live_recording.cc
    live_session.cc
    live_status_readout.cc
    main_window.cc
    main_window_alerts.cc
    main_window_live.cc
    main_window_menus.cc
    main_window_navigation.cc
    navigation_dialog.cc
    media_icons.cc
    offscreen_vtk_window.cc
    options_panel.cc
    overlay_geometry.cc
    palette.cc
    plan_batch.cc
    plan_symbols.cc
    plan_view.cc
    playback_bar.cc
    playback_session.cc
    analysis_session.cc
    recent_recordings.cc
    screenshot_mode.cc
    status_readout.cc
    target_table.cc
    target_selection.h
    target_rows.cc
    target_table_model.cc
    video_overlays.cc
    video_view.cc
    ${PROJECT_SOURCE_DIR}/ui/alert_list.ui
    ${PROJECT_SOURCE_DIR}/ui/connect_cameras_dialog.ui
    ${PROJECT_SOURCE_DIR}/ui/navigation_dialog.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/hull_click_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/hull_source_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/hull_track_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/intrinsics_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/points_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/rig_result_page.ui
    ${PROJECT_SOURCE_DIR}/ui/calibration/source_page.ui
  PUBLIC_LINK lookout::core Qt5::Core Qt5::Gui Qt5::Widgets Qt5::Concurrent ${VTK_LIBRARIES}
  PRIVATE_LINK X11::X11 OpenGL::GLX Qt5::Multimedia)
# Dialogs and wizard pages are Qt Designer forms in ui/ (GUIDE §1): AUTOUIC finds the form of
# each #include "ui_<name>.h" on the search paths and generates the header into the build tree.
set_target_properties(lookout_gui PROPERTIES
  AUTOMOC ON
  AUTOUIC ON
  AUTOUIC_SEARCH_PATHS "${PROJECT_SOURCE_DIR}/ui;${PROJECT_SOURCE_DIR}/ui/calibration")
target_compile_definitions(lookout_gui PRIVATE LOOKOUT_VERSION="${PROJECT_VERSION}")
# VTK's object factories (OpenGL2 rendering, FreeType text) register through autoinit.
vtk_module_autoinit(TARGETS lookout_gui MODULES ${VTK_LIBRARIES})
