# lookout-gui: a few lines of main() on top of lookout_gui.
add_executable(lookout-gui main.cc)
target_link_libraries(lookout-gui PRIVATE lookout::gui)
lookout_target_defaults(lookout-gui)
install(TARGETS lookout-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
