# Installs the libraries, their headers and a CMake package so that find_package(groundhog) works.
include(CMakePackageConfigHelpers)

get_property(groundhog_modules GLOBAL PROPERTY GROUNDHOG_MODULES)
install(TARGETS ${groundhog_modules} EXPORT groundhogTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/groundhog DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_BINARY_DIR}/include/groundhog DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(groundhog_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/groundhog)
install(EXPORT groundhogTargets NAMESPACE groundhog:: DESTINATION ${groundhog_cmake_dir})
configure_package_config_file(cmake/groundhogConfig.cmake.in
  ${PROJECT_BINARY_DIR}/groundhogConfig.cmake INSTALL_DESTINATION ${groundhog_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/groundhogConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/groundhogConfig.cmake ${PROJECT_BINARY_DIR}/groundhogConfigVersion.cmake
              cmake/FindOpenCVHeadless.cmake
        DESTINATION ${groundhog_cmake_dir})
