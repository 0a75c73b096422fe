# Desktop integration and a Debian package whose dependencies are Debian's own (GUIDE §9).
if(LOOKOUT_BUILD_GUI)
  install(FILES packaging/io.github.lookout.Lookout.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES packaging/io.github.lookout.Lookout.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

set(CPACK_PACKAGE_NAME "lookout")
set(CPACK_PACKAGE_VENDOR "Lookout developers")
set(CPACK_PACKAGE_CONTACT "Lookout developers <lookout@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The programs look for their scenarios under the prefix they were built for: package there.
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_STRIP_FILES ON)
# dpkg-shlibdeps turns the linked libraries into Debian package dependencies.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, gstreamer1.0-plugins-good, gstreamer1.0-libav")
include(CPack)
