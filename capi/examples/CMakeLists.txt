# The C API examples as a host builds them: a separate project that finds an
# installed Lantern (cmake -S capi/examples -B ex -DCMAKE_PREFIX_PATH=<prefix>)
# and links Lantern::lantern, nothing else. The in-tree build of cornell_c
# lives in capi/CMakeLists.txt.
cmake_minimum_required(VERSION 3.20)
project(lantern_examples C CXX)

# The examples are written against the API of the tree they ship in, so they
# ask for its MAJOR.MINOR (the top-level project(VERSION)): a package of
# another major version, or an older minor one, is refused at configure time.
set(top "${CMAKE_CURRENT_LIST_DIR}/../../CMakeLists.txt")
file(STRINGS "${top}" lantern_project REGEX "^project\\(Lantern VERSION [0-9]+\\.[0-9]+")
if(NOT lantern_project MATCHES "VERSION ([0-9]+)\\.([0-9]+)")
  message(FATAL_ERROR "capi/examples: no `project(Lantern VERSION X.Y...)` line in ${top}")
endif()
find_package(Lantern ${CMAKE_MATCH_1}.${CMAKE_MATCH_2} REQUIRED)

# One line per example: its source file; the executable takes the file's name.
set(examples
  cornell.c
  host.c
)

foreach(source IN LISTS examples)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_link_libraries(${name} PRIVATE Lantern::lantern m)
endforeach()
