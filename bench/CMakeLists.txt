# Benchmarks: programs, not tests. bench/run_all.sh runs them and writes
# bench/results/.
add_executable(ray_throughput ray_throughput.cpp)
target_link_libraries(ray_throughput PRIVATE lantern lantern_core)

add_executable(cancel_latency cancel_latency.cpp)
target_link_libraries(cancel_latency PRIVATE lantern)
