# The kinhls command-line tool (docs/contracts.md) and its tests. Included from the top-level
# CMakeLists.
set(KH_CLI_DIR ${CMAKE_SOURCE_DIR}/host/cli)
add_executable(kinhls
  ${KH_CLI_DIR}/kinhls.cpp
  ${KH_CLI_DIR}/cmd_ik.cpp
  ${KH_CLI_DIR}/cmd_fk.cpp
  ${KH_CLI_DIR}/cmd_fp.cpp
  ${KH_CLI_DIR}/child.cpp
  ${KH_CLI_DIR}/device.cpp
  ${KH_CLI_DIR}/fk_closed.cpp
  ${KH_CLI_DIR}/fk_fp_kernel.cpp
  ${KH_CLI_DIR}/fk_kernel.cpp
  ${KH_CLI_DIR}/ik_config.cpp
  ${KH_CLI_DIR}/ik_leg.cpp
  ${KH_CLI_DIR}/manifest.cpp
  ${KH_CLI_DIR}/batch.cpp
  ${KH_CLI_DIR}/common.cpp
  ${KH_CLI_DIR}/csv.cpp
  ${KH_CLI_DIR}/options.cpp
  ${KH_CLI_DIR}/variant.cpp)
target_include_directories(kinhls PRIVATE ${KH_CLI_DIR} ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(kinhls PRIVATE kh_driver kh_hls kh_dh_host kh_robot Eigen3::Eigen ${KH_MPFR_LIB} ${KH_GMP_LIB})
# the generator's fingerprint keys the kernel cache, so that a changed rtl_gen never serves a
# configuration it wrote before (configure re-runs when rtl_gen changes: cmake/rtl_gen.cmake)
set(gen_text "")
foreach(f ${KH_RTL_GEN_SOURCES})
  file(SHA1 ${f} h)
  string(APPEND gen_text "${h}")
endforeach()
string(SHA1 KH_GEN_FINGERPRINT "${gen_text}")
target_compile_definitions(kinhls PRIVATE KH_GEN_FINGERPRINT="${KH_GEN_FINGERPRINT}"
  KH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  KH_GEN_DIR="${KH_GEN_DIR}" KH_DH_GEN_DIR="${KH_GEN_DIR}/dh" KH_CACHE_DIR="${CMAKE_BINARY_DIR}/cache"
  KH_PYTHON="${Python3_EXECUTABLE}")
target_compile_features(kinhls PRIVATE cxx_std_17)
set_target_properties(kinhls PROPERTIES CXX_EXTENSIONS OFF)
# -Wall -Wextra -Werror; the HLS headers it includes carry HLS pragmas and loop labels, which
# KH_STRICT_FLAGS exempts (the same set hls/ itself is compiled with)
target_compile_options(kinhls PRIVATE ${KH_STRICT_FLAGS})

# --backend rtl: the bus wrappers of the compiled configurations' pipelined biped cores, verilated
# into a library of their own (Verilator's headers and generated code do not build under -Werror
# -Wextra); the generated cores (DH, floating point) are verilated on first use (device.cpp)
add_library(kh_cli_rtl STATIC ${KH_CLI_DIR}/ik_rtl.cpp)
target_include_directories(kh_cli_rtl PRIVATE ${KH_CLI_DIR})
target_link_libraries(kh_cli_rtl PRIVATE kh_driver_sim)
if(KH_WITH_RTL)
  target_compile_definitions(kh_cli_rtl PRIVATE KH_CLI_WITH_RTL)
  foreach(k ik8 ik16)
    set(mod ${KH_CORE_${k}_pipe_MODULE})
    set(w ${KH_AXI_${mod}_NAME})
    target_include_directories(kh_cli_rtl PRIVATE ${KH_AXI_${mod}_DIR})
    verilate(kh_cli_rtl SOURCES ${KH_AXI_${mod}_DIR}/${w}.v ${KH_CORE_${k}_pipe_SOURCES}
             TOP_MODULE ${w} PREFIX V${w} VERILATOR_ARGS -O3)
  endforeach()
  # the Verilator runtime is the cosimulations' one (cmake/cosim.cmake), compiled once
  get_target_property(srcs kh_cli_rtl SOURCES)
  list(FILTER srcs EXCLUDE REGEX "/include/verilated[a-z_]*\\.cpp$")
  set_target_properties(kh_cli_rtl PROPERTIES SOURCES "${srcs}")
  target_link_libraries(kh_cli_rtl PRIVATE kh_verilated)
  # -O1: the generated model's C++ compiles in about half the time of -O3
  target_compile_options(kh_cli_rtl PRIVATE -O1)
endif()
target_link_libraries(kinhls PRIVATE kh_cli_rtl)

if(KH_WITH_RTL)
  set(KH_CLI_TEST_RTL rtl)
else()
  set(KH_CLI_TEST_RTL nortl)
endif()
add_test(NAME cli_ik COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_cli_ik.sh $<TARGET_FILE:kinhls> ${KH_CLI_TEST_RTL})
set_tests_properties(cli_ik PROPERTIES LABELS "unit")
add_test(NAME cli_fk COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_cli_fk.sh $<TARGET_FILE:kinhls> ${KH_CLI_TEST_RTL})
set_tests_properties(cli_fk PROPERTIES LABELS "unit")
add_test(NAME cli_fp COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_cli_fp.sh $<TARGET_FILE:kinhls> ${KH_CLI_TEST_RTL})
set_tests_properties(cli_fp PROPERTIES LABELS "unit")
add_test(NAME cli_ii COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_cli_ii.sh $<TARGET_FILE:kinhls> ${KH_CLI_TEST_RTL}
         ${KH_GEN_DIR})
set_tests_properties(cli_ii PROPERTIES LABELS "unit")
# the error paths of docs/errors.md that the scripts above do not reach
add_test(NAME cli_errors COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/test_cli_errors.sh $<TARGET_FILE:kinhls>)
set_tests_properties(cli_errors PROPERTIES LABELS "unit")
# cli_fk, cli_fp and cli_ii verilate cores on first use (about 2 minutes each on this 2-core machine):
# started first, they run beside the rest instead of after it. COST orders a parallel ctest
# run before it has timings of its own (a fresh clone has none).
set_tests_properties(cli_fk cli_fp cli_ii PROPERTIES COST 1000)
