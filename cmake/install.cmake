# `cmake --install` (and `make install PREFIX=...`): the valgus command and
# its man page, libvalgus.a and libvalgus.so, the public headers, a CMake package
# (find_package(valgus CONFIG): valgus::valgus is the shared library when
# built with VALGUS_SHARED, else the static one; valgus::valgus_static always) and a pkg-config file. `make package`
# turns the same tree into a Debian package with CPack.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(valgus_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS valgus_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${VALGUS_LIBRARIES} EXPORT valgusTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/valgus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT valgusTargets NAMESPACE valgus:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valgus)
configure_package_config_file(cmake/valgusConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/valgusConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valgus)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/valgusConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/valgusConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/valgusConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/valgus)
# The man page: docs/valgus.1.in with every subcommand's --help
# (cmake/man_page.cmake), rebuilt whenever the command is.
set(VALGUS_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/valgus.1)
add_custom_command(OUTPUT ${VALGUS_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DVALGUS=$<TARGET_FILE:valgus_cli> -DIN=${CMAKE_CURRENT_SOURCE_DIR}/docs/valgus.1.in
          -DOUT=${VALGUS_MAN_PAGE} -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS valgus_cli ${CMAKE_CURRENT_SOURCE_DIR}/docs/valgus.1.in ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Writing the man page valgus.1")
add_custom_target(valgus_man ALL DEPENDS ${VALGUS_MAN_PAGE})
install(FILES ${VALGUS_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
configure_file(cmake/valgus.pc.in ${CMAKE_CURRENT_BINARY_DIR}/valgus.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/valgus.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME valgus)
set(CPACK_PACKAGE_VENDOR "valgus")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CPU renderer and colour-science toolkit")
set(CPACK_PACKAGE_CONTACT "valgus maintainers <valgus@localhost>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# dpkg-shlibdeps finds the run-time libraries (assimp, OpenEXR, TBB, ...);
# the headers need GLM, which has no library to find, and `color diagram`
# its font. Linking the static library needs the -dev packages of its
# dependencies: recommended, not required, for whoever only runs valgus.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libglm-dev, fonts-dejavu-core")
# The Python package (lib/python3/dist-packages/valgus) needs NumPy.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "python3-numpy, libassimp-dev, nlohmann-json3-dev, libpng-dev, libjpeg62-turbo-dev, libopenexr-dev, libtbb-dev, libfreetype-dev, libembree-dev, pkg-config")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
