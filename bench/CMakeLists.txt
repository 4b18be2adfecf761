# Benchmarks: programs, not tests. bench/run_all.sh runs them and writes
# bench/results/. Each parses its arguments with CLI11 (bench_main.h).
add_executable(ray_throughput ray_throughput.cpp)
target_link_libraries(ray_throughput PRIVATE lantern lantern_core CLI11::CLI11)

add_executable(cancel_latency cancel_latency.cpp)
target_link_libraries(cancel_latency PRIVATE lantern CLI11::CLI11)

add_executable(photon_share photon_share.cpp)
target_link_libraries(photon_share PRIVATE lantern_core CLI11::CLI11)

find_path(NANOFLANN_INCLUDE nanoflann.hpp)
if(NANOFLANN_INCLUDE)
  add_executable(kdtree_vs_nanoflann kdtree_vs_nanoflann.cpp)
  target_include_directories(kdtree_vs_nanoflann PRIVATE ${NANOFLANN_INCLUDE})
  target_link_libraries(kdtree_vs_nanoflann PRIVATE lantern_core CLI11::CLI11)
  target_compile_definitions(kdtree_vs_nanoflann PRIVATE LANTERN_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()

add_executable(soak soak.cpp)
target_link_libraries(soak PRIVATE lantern CLI11::CLI11)

add_executable(scale_mesh scale_mesh.cpp)
target_link_libraries(scale_mesh PRIVATE lantern CLI11::CLI11)
