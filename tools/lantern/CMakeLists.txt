add_executable(lantern_cli main.cpp)
set_target_properties(lantern_cli PROPERTIES OUTPUT_NAME lantern)
target_link_libraries(lantern_cli PRIVATE lantern CLI11::CLI11)
