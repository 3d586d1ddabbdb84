# Benchmarks (make bench): Google Benchmark, and measurement tools; not in the sanitizer build.
find_package(benchmark REQUIRED)
add_executable(bench_dh ${CMAKE_SOURCE_DIR}/bench/bench_dh.cpp)
target_include_directories(bench_dh PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/dh ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_dh PRIVATE kh_hls kh_robot ${orocos_kdl_LIBRARIES} benchmark::benchmark)
# the floating-point operators' mean square errors in seed 002's formats (make run: its Table 2)
add_executable(fp_mse ${CMAKE_SOURCE_DIR}/bench/fp_mse.cpp)
target_link_libraries(fp_mse PRIVATE kh_hls ${KH_MPFR_LIB} ${KH_GMP_LIB})
target_compile_options(fp_mse PRIVATE ${KH_STRICT_FLAGS})
