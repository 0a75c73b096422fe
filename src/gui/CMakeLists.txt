# lookout_gui: the Qt Widgets (later VTK) front end on top of lookout_core (GUIDE §1, §4).
lookout_add_library(NAME lookout_gui ALIAS lookout::gui
  SRCS
    application.cc
    demo_recording.cc
    image_convert.cc
    palette.cc
    player_window.cc
    recording_player.cc
    stereo_view.cc
  PUBLIC_LINK lookout::core Qt5::Core Qt5::Gui Qt5::Widgets)
set_target_properties(lookout_gui PROPERTIES AUTOMOC ON)
target_compile_definitions(lookout_gui PRIVATE LOOKOUT_VERSION="${PROJECT_VERSION}")
