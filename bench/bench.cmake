# Benchmarks (make bench): Google Benchmark, and measurement tools; not in the sanitizer build.
find_package(benchmark REQUIRED)
add_executable(bench_dh ${CMAKE_SOURCE_DIR}/bench/bench_dh.cpp)
target_include_directories(bench_dh PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/dh ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_dh PRIVATE kh_hls kh_robot ${orocos_kdl_LIBRARIES} benchmark::benchmark)
# the floating-point operators' mean square errors in seed 002's formats (make run: its Table 2)
add_executable(fp_mse ${CMAKE_SOURCE_DIR}/bench/fp_mse.cpp)
target_link_libraries(fp_mse PRIVATE kh_hls ${KH_MPFR_LIB} ${KH_GMP_LIB})
target_compile_options(fp_mse PRIVATE ${KH_STRICT_FLAGS})
# the biped IK, seed 002's kernel and the floating-point DH chain beside double-precision software
add_executable(bench_kernels ${CMAKE_SOURCE_DIR}/bench/bench_kernels.cpp)
target_include_directories(bench_kernels PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/fpdh/puma560_fp32
                           ${KH_GEN_DIR}/fp/fp24 ${KH_GEN_DIR}/fp/fp32 ${KH_GEN_DIR}/fp/fp64)
target_link_libraries(bench_kernels PRIVATE kh_hls Eigen3::Eigen benchmark::benchmark)
# instructions per item under callgrind (scripts/insn_count.py)
add_executable(insn_count ${CMAKE_SOURCE_DIR}/bench/insn_count.cpp)
target_include_directories(insn_count PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(insn_count PRIVATE kh_hls kh_robot Eigen3::Eigen)
# Verilator throughput of four pipelined cores: built by make bench only (not part of make test)
if(KH_WITH_RTL)
  add_executable(bench_rtl EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/bench_rtl.cpp)
  target_link_libraries(bench_rtl PRIVATE benchmark::benchmark)
  set(g ${KH_GEN_DIR})
  verilate(bench_rtl SOURCES ${g}/cordic/cv16/kh_cordic_cv16_pipe.v TOP_MODULE kh_cordic_cv16_pipe
           PREFIX Vkh_cordic_cv16_pipe VERILATOR_ARGS -O3)
  verilate(bench_rtl SOURCES ${g}/biped/ik8/kh_biped_ik8_pipe.v ${g}/biped/ik8/kh_biped_ik8_leg.v
           ${g}/biped/ik8/kh_cordic_ik8_cv_core.v ${g}/biped/ik8/kh_isqrt_ik8_c5_core.v ${g}/biped/ik8/kh_isqrt_ik8_c6_core.v
           TOP_MODULE kh_biped_ik8_pipe PREFIX Vkh_biped_ik8_pipe VERILATOR_ARGS -O3)
  verilate(bench_rtl SOURCES ${g}/dh/ur5_d12/kh_dh_ur5_d12_pipe.v TOP_MODULE kh_dh_ur5_d12_pipe
           PREFIX Vkh_dh_ur5_d12_pipe VERILATOR_ARGS -O3 -y ${g}/dh/ur5_d12)
  set(f ${g}/fp/fp32)
  verilate(bench_rtl SOURCES ${f}/kh_fp_fp32_fk5_pipe.v ${f}/kh_fp_fp32_fk5_pipe_core.v ${f}/kh_fp_fp32_sincos_core.v
           ${f}/kh_fp_fp32_mul_core.v ${f}/kh_fp_fp32_add_core.v ${f}/kh_fp_fp32_sub_core.v
           TOP_MODULE kh_fp_fp32_fk5_pipe PREFIX Vkh_fp_fp32_fk5_pipe VERILATOR_ARGS -O3)
  get_target_property(srcs bench_rtl SOURCES)
  list(FILTER srcs EXCLUDE REGEX "/include/verilated[a-z_]*\\.cpp$")
  set_target_properties(bench_rtl PROPERTIES SOURCES "${srcs}")
  target_link_libraries(bench_rtl PRIVATE kh_verilated)
  target_compile_options(bench_rtl PRIVATE -O3)
endif()
