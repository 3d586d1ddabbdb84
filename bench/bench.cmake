# Benchmarks (make bench): Google Benchmark, release build only.
find_package(benchmark REQUIRED)
add_executable(bench_dh ${CMAKE_SOURCE_DIR}/bench/bench_dh.cpp)
target_include_directories(bench_dh PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/dh ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_dh PRIVATE kh_hls kh_robot ${orocos_kdl_LIBRARIES} benchmark::benchmark)
