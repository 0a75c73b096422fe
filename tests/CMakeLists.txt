add_subdirectory(core)
if(LOOKOUT_BUILD_GUI)
  add_subdirectory(gui)
endif()
