# Installs libmorphox for programs built on it: the public headers (include/morphox only), the
# shared library with its SONAME, a CMake package and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS morphox_shared morphox_public EXPORT morphoxTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/morphox DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
set(morphox_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/morphox)
install(EXPORT morphoxTargets NAMESPACE morphox:: DESTINATION ${morphox_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/morphoxConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/morphoxConfig.cmake
                              INSTALL_DESTINATION ${morphox_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/morphoxConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/morphoxConfig.cmake
              ${PROJECT_BINARY_DIR}/morphoxConfigVersion.cmake
        DESTINATION ${morphox_cmake_dir})
# The prefix relative to the .pc file, so that `cmake --install --prefix` anywhere works.
file(RELATIVE_PATH morphox_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" morphox_pc_to_prefix "${morphox_pc_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/morphox.pc.in ${PROJECT_BINARY_DIR}/morphox.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/morphox.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
