include(CMakePackageConfigHelpers)
get_property(modules GLOBAL PROPERTY MINTIME_MODULES)
install(TARGETS ${modules} EXPORT mintimeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/mintime DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mintime/scripts)
install(EXPORT mintimeTargets NAMESPACE mintime:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
configure_package_config_file(cmake/mintimeConfig.cmake.in
  "${PROJECT_BINARY_DIR}/mintimeConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/mintimeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/mintimeConfig.cmake" "${PROJECT_BINARY_DIR}/mintimeConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mintime)
