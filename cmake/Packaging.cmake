# Desktop integration, manual pages, the Debian copyright and changelog, and a Debian package
# whose dependencies are Debian's own (GUIDE §9). scripts/check-package.sh builds the package
# and checks it with lintian.
#
# The package installs under /usr (Debian policy leaves /usr/local to the administrator). The
# programs find their scenarios in LOOKOUT_DATA_DIR, compiled in from CMAKE_INSTALL_PREFIX, so
# the tree that is packaged must be configured with -DCMAKE_INSTALL_PREFIX=/usr; cpack -G DEB
# stops with a message otherwise (packaging/CPackProjectConfig.cmake). The default prefix
# (/usr/local) stays for `cmake --install`, and the build tree reads the source tree's resources.

set(_pkg_src "${PROJECT_SOURCE_DIR}/packaging")
set(_pkg_out "${PROJECT_BINARY_DIR}/packaging")
set(_pkg_docdir "${CMAKE_INSTALL_DATADIR}/doc/lookout")  # Debian's name, not DOCDIR's "Lookout"
find_program(LOOKOUT_GZIP gzip REQUIRED)

# Compresses SOURCE into ${_pkg_out}/NAME.gz the way Debian wants it: gzip -9n (best, and no
# name or time stamp, so the package builds the same bytes twice).
function(lookout_gzip_file SOURCE NAME)
  set(_plain "${_pkg_out}/${NAME}")
  add_custom_command(
    OUTPUT "${_plain}.gz"
    COMMAND "${CMAKE_COMMAND}" -E copy "${SOURCE}" "${_plain}"
    COMMAND "${LOOKOUT_GZIP}" -9nf "${_plain}"
    DEPENDS "${SOURCE}"
    COMMENT "Compressing ${NAME}"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY LOOKOUT_PACKAGING_FILES "${_plain}.gz")
endfunction()

# packaging/changelog is in Debian changelog format; its newest entry gives the package
# revision (0.1.0-1: upstream version 0.1.0, the first package of it).
file(STRINGS "${_pkg_src}/changelog" _changelog_top LIMIT_COUNT 1)
if(NOT _changelog_top MATCHES "^lookout \\(([^()-]+)-([^()-]+)\\) ")
  message(FATAL_ERROR "packaging/changelog: the first line must read "
                      "'lookout (VERSION-REVISION) DISTRIBUTION; urgency=...', got '${_changelog_top}'")
endif()
set(_changelog_upstream "${CMAKE_MATCH_1}")
set(_changelog_revision "${CMAKE_MATCH_2}")
if(NOT _changelog_upstream STREQUAL PROJECT_VERSION)
  message(WARNING "packaging/changelog's newest entry is for ${_changelog_upstream}, the project "
                  "is ${PROJECT_VERSION}: add a changelog entry before packaging (cpack refuses)")
endif()

lookout_gzip_file("${_pkg_src}/changelog" changelog.Debian)
configure_file("${_pkg_src}/lookout.1.in" "${_pkg_out}/man/lookout.1" @ONLY)
lookout_gzip_file("${_pkg_out}/man/lookout.1" lookout.1)
if(LOOKOUT_BUILD_GUI)
  configure_file("${_pkg_src}/lookout-gui.1.in" "${_pkg_out}/man/lookout-gui.1" @ONLY)
  lookout_gzip_file("${_pkg_out}/man/lookout-gui.1" lookout-gui.1)
endif()
get_property(_pkg_files GLOBAL PROPERTY LOOKOUT_PACKAGING_FILES)
add_custom_target(lookout_packaging_files ALL DEPENDS ${_pkg_files})

install(FILES "${_pkg_src}/copyright" DESTINATION "${_pkg_docdir}")
install(FILES "${_pkg_out}/changelog.Debian.gz" DESTINATION "${_pkg_docdir}")
install(FILES "${_pkg_out}/lookout.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
if(LOOKOUT_BUILD_GUI)
  install(FILES "${_pkg_out}/lookout-gui.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
  install(FILES "${_pkg_src}/io.github.lookout.Lookout.desktop"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
  install(FILES "${_pkg_src}/io.github.lookout.Lookout.svg"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
endif()

set(CPACK_PACKAGE_NAME "lookout")
set(CPACK_PACKAGE_VENDOR "Lookout developers")
# No project address exists yet: a no-reply one, not a made-up mailbox.
set(CPACK_PACKAGE_CONTACT "Lookout developers <lookout@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION_FILE "${_pkg_src}/description.txt")  # the extended description
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_DEBIAN_PACKAGE_RELEASE "${_changelog_revision}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
# dpkg-shlibdeps turns the linked libraries into Debian package dependencies.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libqt5multimedia5-plugins: the audio outputs the alert tones play on (without it alerts are
# visual only, and the status bar says so).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "ffmpeg, gstreamer1.0-plugins-good, gstreamer1.0-libav, libqt5multimedia5-plugins")
# Read by packaging/CPackProjectConfig.cmake when cpack runs.
set(CPACK_LOOKOUT_DATA_DIR "${LOOKOUT_DATA_DIR}")
set(CPACK_LOOKOUT_DATA_DIR_RELATIVE "${CMAKE_INSTALL_DATADIR}/lookout")
set(CPACK_LOOKOUT_CHANGELOG_VERSION "${_changelog_upstream}")
set(CPACK_PROJECT_CONFIG_FILE "${_pkg_src}/CPackProjectConfig.cmake")
include(CPack)
