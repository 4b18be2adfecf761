# liblantern.so: the stable C API over lantern_core. Only ltn* symbols are
# exported (version script + hidden visibility); SOVERSION = major version.
# One file a job: handles and errors, objects, rendering, statistics, inspection; and
# enums.cpp, which only checks that the C enums are the core's.
add_library(lantern SHARED src/handles.cpp src/objects.cpp src/rendering.cpp src/inspection.cpp src/statistics.cpp src/enums.cpp)
# The headers: the source tree's while building, the installed ones for a host (cmake/LanternPackage.cmake).
target_include_directories(lantern PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(lantern PRIVATE ${PROJECT_SOURCE_DIR})  # capi/src/*.h
target_compile_definitions(lantern PRIVATE LANTERN_BUILDING_LIBRARY)
target_link_libraries(lantern PRIVATE lantern_core)
set_target_properties(lantern PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lantern.map)
target_link_options(lantern PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/lantern.map)
if(NOT LANTERN_FUZZ)
  # The fuzz build leaves libFuzzer's coverage symbols to the fuzz executable.
  target_link_options(lantern PRIVATE -Wl,--no-undefined)
endif()

# "Other hosts": a Cornell box built from buffers through the C API alone.
add_executable(cornell_c examples/cornell.c)
set_target_properties(cornell_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(cornell_c PRIVATE lantern)
# ... and a host's whole round: buffers, an image in memory, async renders
# with progress and cancel, a camera per renderer, statistics by name.
add_executable(host_c examples/host.c)
set_target_properties(host_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(host_c PRIVATE lantern m)

# install(): liblantern.so, its headers, the CMake package and lantern.pc.
include(${PROJECT_SOURCE_DIR}/cmake/LanternPackage.cmake)
