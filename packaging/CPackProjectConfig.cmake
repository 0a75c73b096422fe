# Read by cpack for every generator (CPACK_PROJECT_CONFIG_FILE, set in cmake/Packaging.cmake):
# a Debian package is refused when the programs in it would not find their scenarios.
if(CPACK_GENERATOR STREQUAL "DEB")
  set(_packaged_data_dir "${CPACK_PACKAGING_INSTALL_PREFIX}/${CPACK_LOOKOUT_DATA_DIR_RELATIVE}")
  if(NOT CPACK_LOOKOUT_DATA_DIR STREQUAL _packaged_data_dir)
    message(FATAL_ERROR
      "lookout: the package puts the scenarios in ${_packaged_data_dir}, but the programs were "
      "built to look in ${CPACK_LOOKOUT_DATA_DIR}. Configure the build with "
      "-DCMAKE_INSTALL_PREFIX=${CPACK_PACKAGING_INSTALL_PREFIX} and build it again.")
  endif()
  if(NOT CPACK_LOOKOUT_CHANGELOG_VERSION STREQUAL CPACK_PACKAGE_VERSION)
    message(FATAL_ERROR
      "lookout: packaging/changelog's newest entry is for ${CPACK_LOOKOUT_CHANGELOG_VERSION}, "
      "the project is ${CPACK_PACKAGE_VERSION}: add an entry for it.")
  endif()
endif()
