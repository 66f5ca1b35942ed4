# bench_can: codec speed (anywhere) and the 12-motor tick round trip (needs vcan: scripts/can/run_hil.sh --suite bench).
add_executable(bench_can bench_can.cpp)
target_link_libraries(bench_can PRIVATE jump::robot_interface benchmark::benchmark_main Threads::Threads)
