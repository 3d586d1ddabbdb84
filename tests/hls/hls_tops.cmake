# The HLS tops (hls/top/kh_top_body.h, generated per core by rtl_gen axi) compiled as C99 with the
# HLS subset's flags and their testbench (tests/hls/kh_top_tb.c) run: one core of every kind and
# every floating-point operator. This is the HLS flow's C simulation, natively; no HLS tool runs.
set(_kh_tops cordic_cv16_pipe cordic_cr32_fold cordic_hv8_pipe biped_ik8_pipe dh_ur5_d12_pipe dh_ur5_d12_cfr
    fp_fp32_add fp_fp32_sub fp_fp64_mul fp_fp24_sin fp_fp24_cos fp_fp43_atan fp_fp32_fk5_pipe fp_fp32ftz_fk5_sched)
foreach(x ${_kh_tops})
  set(d ${KH_AXI_DIR}/kh_${x})
  file(READ ${d}/kh_axi_${x}.json js)
  string(JSON core_dir GET "${js}" core_dir)
  set(t hls_top_${x})
  add_executable(${t} ${d}/kh_top_${x}.c ${CMAKE_SOURCE_DIR}/tests/hls/kh_top_tb.c)
  target_compile_definitions(${t} PRIVATE KH_TOP_H="kh_top_${x}.h")
  target_include_directories(${t} PRIVATE ${d} ${d}/${core_dir} ${KH_AXI_DIR})
  target_link_libraries(${t} PRIVATE kh_hls)
  target_compile_options(${t} PRIVATE ${KH_STRICT_FLAGS})
  add_test(NAME ${t} COMMAND ${t})
  set_tests_properties(${t} PROPERTIES LABELS "unit")
endforeach()
