# Installs liblantern as a package a host links in two lines: CMake's
#   find_package(Lantern 1.0 REQUIRED)  target_link_libraries(app PRIVATE Lantern::lantern)
# or pkg-config's `cc app.c $(pkg-config --cflags --libs lantern)`.
# Included from capi/CMakeLists.txt, after the `lantern` target is defined.
#
# What a host gets is the C API alone: liblantern.so (SONAME = major version),
# lantern/lantern.h and lantern/lantern.hpp. The core is a static library
# linked into liblantern.so, and Embree, TBB, OpenImageIO and tinygltf are
# its private shared dependencies, found by the dynamic loader through
# liblantern.so's own NEEDED entries: no core header is installed and the
# CMake package needs no find_dependency.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LANTERN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Lantern)

install(TARGETS lantern EXPORT LanternTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.h
              ${PROJECT_SOURCE_DIR}/capi/include/lantern/lantern.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lantern)
install(EXPORT LanternTargets NAMESPACE Lantern:: DESTINATION ${LANTERN_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LanternConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/LanternConfig.cmake INSTALL_DESTINATION ${LANTERN_CMAKE_DIR})
# The C ABI changes only with the major version (docs/c-api-versioning.md):
# a host asking for 1.2 accepts 1.2 to 1.x, never 2.0.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LanternConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LanternConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/LanternConfigVersion.cmake
        DESTINATION ${LANTERN_CMAKE_DIR})

# lantern.pc names the prefix the files land in, which `cmake --install
# --prefix` may choose after configuration: so it is written at install time,
# from a template whose other fields are filled now.
set(LANTERN_PC_PREFIX "@LANTERN_PC_PREFIX@")  # kept for the install-time pass
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(LANTERN_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(LANTERN_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/lantern.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lantern.pc.in @ONLY)
install(CODE "
  set(LANTERN_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  configure_file(\"${CMAKE_CURRENT_BINARY_DIR}/lantern.pc.in\" \"${CMAKE_CURRENT_BINARY_DIR}/lantern.pc\" @ONLY)")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lantern.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
