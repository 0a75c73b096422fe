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
    # A binary links the layers its files include (and theirs, through DEPS), not the whole
    # core: a layer's tests build without the layers above it (the TSan step of CI builds few).
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*)
    set(layers_included lookout::${dir})
    foreach(source ${dir_sources})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
      file(STRINGS ${source} includes REGEX "^#include \"core/[a-z_]+/")
      foreach(line ${includes})
        string(REGEX REPLACE "^#include \"core/([a-z_]+)/.*" "lookout::\\1" layer "${line}")
        list(APPEND layers_included ${layer})
      endforeach()
    endforeach()
    list(REMOVE_DUPLICATES layers_included)
    lookout_add_test(NAME core_${dir}_test SRCS ${dir_tests}
      LINK ${layers_included} nlohmann_json::nlohmann_json yaml-cpp LABELS ${labels})
  endif()
endforeach()
