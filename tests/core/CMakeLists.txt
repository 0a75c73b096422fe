# One test binary per core folder; files are <source>_test.cc mirroring src/core (GUIDE §7).
get_property(layers GLOBAL PROPERTY LOOKOUT_CORE_LAYERS)
foreach(dir ${layers})
  file(GLOB dir_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  # The goal tests render and score whole scenes: minutes, not seconds.
  set(labels)
  if(dir STREQUAL "eval")
    set(labels slow)
  endif()
  if(dir_tests)
    lookout_add_test(NAME core_${dir}_test SRCS ${dir_tests}
      LINK lookout::core nlohmann_json::nlohmann_json yaml-cpp LABELS ${labels})
  endif()
endforeach()
