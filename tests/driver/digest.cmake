# model_digest (tests/driver/model_digest.c): the same lines on every machine; scripts/test_cross.sh
# compares the native run with each target's.
add_executable(model_digest ${CMAKE_SOURCE_DIR}/tests/driver/model_digest.c)
target_link_libraries(model_digest PRIVATE kh_driver)
target_compile_options(model_digest PRIVATE ${KH_STRICT_FLAGS})
foreach(x biped_ik8_fold cordic_cr32_pipe cordic_cv16_pipe cordic_hv8_pipe dh_panda_d32_pipe dh_ur5_d12_cfr
          dh_ur5_d12_pipe fp_fp24_sin fp_fp32_fk5_pipe fp_fp32_mul fp_fp64_add fp_fp64_atan)
  target_include_directories(model_digest PRIVATE ${KH_AXI_DIR}/kh_${x})
endforeach()
foreach(f fp24 fp32 fp64)
  target_include_directories(model_digest PRIVATE ${KH_GEN_DIR}/fp/${f})
endforeach()
