# test_kernels' headers: the wrappers whose ports it compares, and the configurations it runs;
# the DH chain's is generated here (the cross builds do not run tests/tests.cmake's generators)
execute_process(
  COMMAND ${Python3_EXECUTABLE} -m rtl_gen fpdh --fmt ${CMAKE_SOURCE_DIR}/specs/fp/fp32.json --robot puma560
          --out ${KH_GEN_DIR}/fpdh_kernels
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rtl_gen fpdh (test_kernels) failed (${rc})")
endif()
foreach(x biped_ik16_fold biped_ik8_pipe dh_panda_d32_pipe dh_ur5_d12_cfr dh_ur5_d12_pipe fp_fp24_fk5_pipe fp_fp24_sin
          fp_fp64_mul)
  target_include_directories(test_kernels PRIVATE ${KH_AXI_DIR}/kh_${x})
endforeach()
target_include_directories(test_kernels PRIVATE ${KH_GEN_DIR}/fp/fp24 ${KH_GEN_DIR}/fp/fp64
                           ${KH_GEN_DIR}/fpdh_kernels/puma560_fp32)
