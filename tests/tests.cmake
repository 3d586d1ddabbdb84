# Tests: C model vs double (accuracy), and generated RTL vs C model (cosim, Verilator).
include(GoogleTest)

add_executable(test_cordic_accuracy ${CMAKE_SOURCE_DIR}/tests/accuracy/test_cordic_accuracy.cpp)
target_link_libraries(test_cordic_accuracy PRIVATE kh_hls GTest::gtest_main)
gtest_discover_tests(test_cordic_accuracy PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_isqrt ${CMAKE_SOURCE_DIR}/tests/accuracy/test_isqrt.cpp)
target_link_libraries(test_isqrt PRIVATE kh_hls GTest::gtest_main)
gtest_discover_tests(test_isqrt PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_biped_ik ${CMAKE_SOURCE_DIR}/tests/kernels/test_biped_ik.cpp)
target_include_directories(test_biped_ik PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(test_biped_ik PRIVATE kh_hls GTest::gtest_main Eigen3::Eigen)
gtest_discover_tests(test_biped_ik PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

include(${CMAKE_SOURCE_DIR}/tests/hls/hls_tops.cmake)

# libkinhls without RTL: layout, model backend, memory-mapped bus, the bus backend's error paths
add_executable(test_driver ${CMAKE_SOURCE_DIR}/tests/driver/test_driver.cpp)
target_link_libraries(test_driver PRIVATE kh_driver GTest::gtest_main)
gtest_discover_tests(test_driver PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
# libkinhls per kernel (kh_kernels.h): layouts against the generated wrapper headers, batches
# against the C models
add_executable(test_kernels ${CMAKE_SOURCE_DIR}/tests/driver/test_kernels.cpp)
target_link_libraries(test_kernels PRIVATE kh_driver GTest::gtest_main)
include(${CMAKE_SOURCE_DIR}/tests/driver/kernels.cmake)
gtest_discover_tests(test_kernels PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The planar two-link arm: its C model against long double within docs/arm2.md's bound, per kernel
foreach(k ${KH_CORES_arm2})
  set(t test_arm2_${k})
  add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/kernels/test_arm2.cpp)
  string(REPLACE "_" "" tn "Arm2${k}")
  target_compile_definitions(${t} PRIVATE KH_CFG=${KH_CORE_${k}_SYMBOL} KH_CFG_H="${KH_CORE_${k}_HEADER}"
    KH_TEST_NAME=${tn})
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/accuracy)
  target_link_libraries(${t} PRIVATE kh_hls GTest::gtest_main)
  gtest_discover_tests(${t} PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
endforeach()
# Floating point: bit for bit against the CPU (binary32/64) and MPFR set to the format.
add_executable(test_fp_ops ${CMAKE_SOURCE_DIR}/tests/fp/test_fp_ops.cpp)
target_include_directories(test_fp_ops PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(test_fp_ops PRIVATE kh_hls GTest::gtest_main ${KH_MPFR_LIB} ${KH_GMP_LIB})
gtest_discover_tests(test_fp_ops PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
add_executable(test_fp_trig ${CMAKE_SOURCE_DIR}/tests/fp/test_fp_trig.cpp)
target_include_directories(test_fp_trig PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(test_fp_trig PRIVATE kh_hls GTest::gtest_main ${KH_MPFR_LIB} ${KH_GMP_LIB})
gtest_discover_tests(test_fp_trig PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

if(KH_WITH_RTL)
  include(${CMAKE_SOURCE_DIR}/cmake/cosim.cmake)
  # `make test` cosimulates every architecture of every kernel family, and every robot and
  # format in at least one architecture. The cores below repeat an architecture that it
  # cosimulates for another robot or format; they are built and run with KH_COSIM_ALL (`make
  # test-long`), as are the graph variants left out below. Each is one more model to build: with
  # them the fresh-clone `make test` took 23 to 25 minutes on 2 cores, past its 20.
  set(KH_COSIM_LONG_ONLY
    # CFR-CORDIC and bit-serial DH: the PUMA 560's CFR core and sanchez5's both stay (ur5's CFR
    # core on AXI too)
    cosim_dh_ur5_d12_cfr cosim_dh_panda_d12_cfr cosim_dh_ur5_d12_serial cosim_dh_panda_d12_serial
    cosim_dh_puma560_d12_serial
    # a subtractor is its format's adder with the sign flipped, a cosine its sine's core: fp24's
    # and fp32's stay, as do the adders and sines of every format
    cosim_fp_fp43_sub cosim_fp_fp43_cos cosim_fp_fp64_sub cosim_fp_fp64_cos
    cosim_fp_fp32ftz_sub cosim_fp_fp32ftz_cos cosim_fp_fp32ftz_cos_mult18
    # seed 002's scheduled kernel: fp24's, fp32's and the graph's II points stay; fp43 and
    # fp32ftz are the same builder at another width or with subnormals flushed
    cosim_fp_fp43_fk5_sched cosim_fp_fp32ftz_fk5_sched
    # seed 002's kernel in binary64: the fp64 operators and the kernel in four other formats stay
    cosim_fp_fp64_fk5_pipe cosim_fp_fp64_fk5_sched
    # and in fp32p, binary32 on deeper units (the add, mul and sin cosimulations stay): the
    # kernels' builders are the other formats'; its atan is fp32's line for line (round_stages
    # leaves atan as it is), its sub the add with the sign flipped, and its cos the sin's core
    cosim_fp_fp32p_fk5_pipe cosim_fp_fp32p_fk5_sched cosim_fp_fp32p_atan cosim_fp_fp32p_sub
    cosim_fp_fp32p_cos
    # the floating-point DH chain: both test robots in fp24, seed 002's robot in fp32, and each
    # test robot at one of the shared-unit IIs
    cosim_fpdh_fpdh_std_fp32 cosim_fpdh_fpdh_mod_fp32 cosim_fpdh_fpdh_std_fp24_ii2
    cosim_fpdh_fpdh_mod_fp24_ii13
    # the biped at the seed's accuracy: the pipeline and the folded core are ik8's generators at
    # other widths; its graph's sequential point stays
    cosim_biped_ik8s_pipe cosim_biped_ik8s_fold)
  function(kh_cosim_in_make_test test out)
    if(KH_COSIM_ALL OR NOT test IN_LIST KH_COSIM_LONG_ONLY)
      set(${out} ON PARENT_SCOPE)
    else()
      set(${out} OFF PARENT_SCOPE)
    endif()
  endfunction()
  # every generated core's variants, as their manifests give them (module, sources, latency, II)
  foreach(core ${KH_CORES_cordic})
    set(d ${KH_CORE_${core}_DIR})
    set(mode ${KH_CORE_${core}_P_mode})
    if(mode STREQUAL "cv")
      set(mode_id 0)
    elseif(mode STREQUAL "cr")
      set(mode_id 1)
    else()
      set(mode_id 2)
    endif()
    foreach(variant ${KH_CORE_${core}_VARIANTS})
      # the dataflow graph's ii<N> variants of cv32 in `make test` (1, 2, a middle II, seq, and
      # chained for 100 MHz at II 1 and 2: ii<N>_c100); every core's with KH_COSIM_ALL (make
      # test-long): each is one more model to build
      if(variant MATCHES "^ii[0-9]+" AND NOT KH_COSIM_ALL AND NOT core STREQUAL "cv32")
        continue()
      endif()
      set(t cosim_cordic_${core}_${variant})
      set(top ${KH_CORE_${core}_${variant}_MODULE})
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_cordic_cosim.cpp)
      # a streaming core (the pipeline, a dataflow graph at any II) is checked for its latency
      # and one result every II cycles, the folded core for its cycles per vector
      if(variant STREQUAL "fold")
        set(pipe 0)
        set(cycles ${KH_CORE_${core}_${variant}_II})
      else()
        set(pipe 1)
        set(cycles ${KH_CORE_${core}_${variant}_LATENCY})
      endif()
      string(REPLACE "_" "" tname "Cordic_${core}_${variant}")
      target_compile_definitions(${t} PRIVATE
        KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_CFG=${KH_CORE_${core}_SYMBOL}
        KH_CFG_H="${KH_CORE_${core}_HEADER}" KH_MODE=${mode_id} KH_PIPE=${pipe} KH_CYCLES=${cycles}
        KH_II=${KH_CORE_${core}_${variant}_II} KH_TAKE_WAIT=${KH_CORE_${core}_${variant}_TAKE_WAIT} KH_TEST_NAME=${tname})
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
      target_link_libraries(${t} PRIVATE kh_hls GTest::gtest)
      kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${core}_${variant}_SOURCES})
    endforeach()
  endforeach()
  foreach(k ${KH_CORES_arm2})
    foreach(variant ${KH_CORE_${k}_VARIANTS})
      set(t cosim_arm2_${k}_${variant})
      set(top ${KH_CORE_${k}_${variant}_MODULE})
      string(REPLACE "_" "" tn "CosimArm2_${k}_${variant}")
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_arm2_cosim.cpp)
      target_compile_definitions(${t} PRIVATE KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_CFG=${KH_CORE_${k}_SYMBOL}
        KH_CFG_H="${KH_CORE_${k}_HEADER}" KH_CYCLES=${KH_CORE_${k}_${variant}_LATENCY} KH_TEST_NAME=${tn})
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${KH_CORE_${k}_DIR})
      target_link_libraries(${t} PRIVATE kh_hls GTest::gtest)
      kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${k}_${variant}_SOURCES})
    endforeach()
  endforeach()
  foreach(k ${KH_CORES_dh})
    set(d ${KH_CORE_${k}_DIR})
    set(drive "")
    math(EXPR last "${KH_CORE_${k}_P_n_joints} - 1")
    foreach(j RANGE ${last})
      string(APPEND drive "KH_Q(${j})")
    endforeach()
    # pipe and fold always; serial, cfr and the dataflow graph's ii<N> where the spec asks for
    # them. In `make test` the graph of one robot and spec (seed 001's PUMA 560 at d12) at II 2
    # and at its sequential point: each variant is one more model to build, and the fresh-clone
    # run with every II of it (and of ik8) took 23 min, past the 20; KH_COSIM_ALL (make
    # test-long) builds every robot's at every II.
    foreach(variant ${KH_CORE_${k}_VARIANTS})
      if(variant MATCHES "^ii[0-9]+$" AND NOT KH_COSIM_ALL AND NOT (k STREQUAL "puma560_d12" AND
         (variant STREQUAL "ii2" OR KH_CORE_${k}_${variant}_II GREATER 100)))
        continue()
      endif()
      set(t cosim_dh_${k}_${variant})
      kh_cosim_in_make_test(${t} kept)
      if(NOT kept)
        continue()
      endif()
      set(top ${KH_CORE_${k}_${variant}_MODULE})
      set(vsrc ${KH_CORE_${k}_${variant}_SOURCES})
      string(REPLACE "_" "" tn "CosimDh_${k}_${variant}")
      if(KH_CORE_${k}_${variant}_II EQUAL 1 OR variant MATCHES "^ii[0-9]+$")
        # streaming (pipelines, the dataflow graph at any II): latency, a pose every II cycles
        set(pipe 1)
        set(cycles ${KH_CORE_${k}_${variant}_LATENCY})
        set(fold_lat 0)
      else()
        # folded and bit-serial: one pose at a time, the same latency and throughput checks
        set(pipe 0)
        set(cycles ${KH_CORE_${k}_${variant}_II})
        set(fold_lat ${KH_CORE_${k}_${variant}_LATENCY})
      endif()
      if(variant STREQUAL "cfr")
        set(model 1)  # the CFR-CORDIC kernel has its own C model
      else()
        set(model 0)
      endif()
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_dh_cosim.cpp)
      target_compile_definitions(${t} PRIVATE
        KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_CFG=${KH_CORE_${k}_SYMBOL} KH_CFG_H="${KH_CORE_${k}_HEADER}"
        KH_PIPE=${pipe} KH_CYCLES=${cycles} KH_FOLD_LATENCY=${fold_lat} KH_TEST_NAME=${tn} KH_MODEL_CFR=${model}
        KH_II=${KH_CORE_${k}_${variant}_II} KH_TAKE_WAIT=${KH_CORE_${k}_${variant}_TAKE_WAIT}
        "KH_DRIVE_JOINTS=${drive}")
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
      target_link_libraries(${t} PRIVATE kh_hls GTest::gtest)
      set(args "")
      set(cost 0)
      if(variant STREQUAL "serial")
        # 2,320 to 4,105 clocks a pose: 10^5 poses take 91 to 148 s per robot,
        # too much of `make test`'s 20 minutes; 2 x 10^4 (7 x 10^7 clocks for the PUMA 560)
        # take 17 to 32 s. The 10^5 runs are in docs/dh_fk.md; `make test-long` runs more.
        # Still the longest cosims, so they start first.
        set(args --vectors 20000)
        set(cost 500)
      elseif(variant MATCHES "^ii[0-9]+$" AND KH_CORE_${k}_${variant}_II GREATER 100)
        # a pose every II > 100 clocks (the graph on one unit of every kind): 2 x 10^4 poses,
        # as the biped's sequential point below, for the same reason
        set(args --vectors 20000)
        set(cost 300)
      endif()
      kh_cosim(${t} TOP ${top} SOURCES ${vsrc} ARGS ${args} COST ${cost})
    endforeach()
  endforeach()
  foreach(k ${KH_CORES_biped})
    set(d ${KH_CORE_${k}_DIR})
    foreach(variant ${KH_CORE_${k}_VARIANTS})
      # the graph at II 2 and at its sequential point in `make test` (the DH kernels' reason);
      # every II with KH_COSIM_ALL
      if(variant MATCHES "^ii[0-9]+$" AND NOT KH_COSIM_ALL AND NOT variant STREQUAL "ii2" AND
         NOT KH_CORE_${k}_${variant}_II GREATER 100)
        continue()
      endif()
      set(t cosim_biped_${k}_${variant})
      kh_cosim_in_make_test(${t} kept)
      if(NOT kept)
        continue()
      endif()
      set(top ${KH_CORE_${k}_${variant}_MODULE})
      set(vsrc ${KH_CORE_${k}_${variant}_SOURCES})
      string(TOUPPER ${k} K)
      # streaming (the pipeline, the dataflow graph at any II): latency and one solution every
      # II cycles; the folded kernel: its cycles per solution
      if(variant STREQUAL "fold")
        set(pipe 0)
        set(cycles ${KH_CORE_${k}_${variant}_II})
        set(tn CosimBiped${K}Fold)
      else()
        set(pipe 1)
        set(cycles ${KH_CORE_${k}_${variant}_LATENCY})
        string(REPLACE "ii" "Ii" vn ${variant})
        string(REPLACE "pipe" "Pipe" vn ${vn})
        set(tn CosimBiped${K}${vn})
      endif()
      # the graph's block products also in the branch that ECP5 synthesis reads (KH_FP_VARGS_mult18
      # below): for ik8, whose products all fit one MULT18X18D, at II 2 in `make test` and at
      # II 1, the placed point, with KH_COSIM_ALL
      set(branches plain)
      if(k STREQUAL "ik8" AND variant MATCHES "^ii[12]$")
        set(branches plain mult18)
      endif()
      foreach(b ${branches})
        set(m "")
        set(vargs "")
        if(b STREQUAL "mult18")
          set(m _mult18)
          set(vargs -DKH_ECP5_MULT18 -y ${CMAKE_SOURCE_DIR}/tests/cosim/ecp5)
        endif()
        add_executable(${t}${m} ${CMAKE_SOURCE_DIR}/tests/cosim/test_biped_cosim.cpp)
        target_compile_definitions(${t}${m} PRIVATE
          KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_CFG=${KH_CORE_${k}_SYMBOL} KH_CFG_H="${KH_CORE_${k}_HEADER}"
          KH_PIPE=${pipe} KH_CYCLES=${cycles} KH_II=${KH_CORE_${k}_${variant}_II}
          KH_TAKE_WAIT=${KH_CORE_${k}_${variant}_TAKE_WAIT} KH_TEST_NAME=${tn}${m})
        target_include_directories(${t}${m} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
        target_link_libraries(${t}${m} PRIVATE kh_hls GTest::gtest)
        set(args "")
        set(cost 0)
        if(KH_CORE_${k}_${variant}_II GREATER 100)
          # a solution every II > 100 clocks: ik8 at II 240 took 68 s for 10^5 solutions (2.4 x 10^7
          # clocks), too much of `make test`'s 20 minutes; 2 x 10^4 take 10 s of CPU. Started first.
          set(args --vectors 20000)
          set(cost 300)
        endif()
        kh_cosim(${t}${m} TOP ${top} SOURCES ${vsrc} ARGS ${args} COST ${cost} VARGS ${vargs})
        if(variant STREQUAL "fold")
          # -O3, not kh_cosim's -O1: 800 clocks a pose; ik16's took 33 s at -O1, 21 s at -O3
          target_compile_options(${t}${m} PRIVATE -O3)
        endif()
      endforeach()
    endforeach()
  endforeach()
  # The branch that ECP5 synthesis reads (-DKH_ECP5_MULT18: block products in MULT18X18Ds'
  # output registers, rtl_gen/hdl/pipeline.py) cosimulated too, with the project's model of that one
  # MULT18X18D mode (tests/cosim/ecp5), for fp32ftz: the format of the placed and routed kernel.
  # "plain" is the other branch, which every format's cosimulations run (test names unsuffixed).
  set(KH_FP_VARGS_plain "")
  set(KH_FP_VARGS_mult18 -DKH_ECP5_MULT18 -y ${CMAKE_SOURCE_DIR}/tests/cosim/ecp5)
  foreach(f ${KH_CORES_fp})
    set(KH_FP_BRANCHES_${f} plain)
  endforeach()
  set(KH_FP_BRANCHES_fp32ftz plain mult18)
  foreach(f ${KH_CORES_fp})
    set(d ${KH_CORE_${f}_DIR})
    set(F ${KH_CORE_${f}_SYMBOL})
    string(TOUPPER ${f} FN)
    set(op_id 0)
    # the operators in the order of the cosimulation's KH_OP (tests/cosim/test_fp_cosim.cpp)
    foreach(op add sub mul sin cos atan)
      string(TOUPPER ${op} OP)
      set(t cosim_fp_${f}_${op})
      set(top ${KH_CORE_${f}_${op}_MODULE})
      kh_cosim_in_make_test(${t} kept)
      foreach(b ${KH_FP_BRANCHES_${f}})
        if(NOT kept)
          break()
        elseif(b STREQUAL "plain")
          set(m "")
        elseif(op STREQUAL "add" OR op STREQUAL "sub")
          continue()  # no product: both branches are one
        else()
          set(m _${b})
        endif()
        add_executable(${t}${m} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_cosim.cpp)
        target_compile_definitions(${t}${m} PRIVATE
          KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_FMT=${F}_FMT KH_FMT_H="${KH_CORE_${f}_HEADER}"
          KH_OP=${op_id} KH_CYCLES=${KH_CORE_${f}_${op}_LATENCY} KH_TEST_NAME=CosimFp${FN}${OP})
        target_include_directories(${t}${m} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
        target_link_libraries(${t}${m} PRIVATE kh_hls GTest::gtest)
        kh_cosim(${t}${m} TOP ${top} SOURCES ${KH_CORE_${f}_${op}_SOURCES} VARGS ${KH_FP_VARGS_${b}})
      endforeach()
      math(EXPR op_id "${op_id} + 1")
    endforeach()
    # seed 002's kernel, when the format spec names its robot
    if("fk5_pipe" IN_LIST KH_CORE_${f}_VARIANTS)
      set(t cosim_fp_${f}_fk5_pipe)
      set(top ${KH_CORE_${f}_fk5_pipe_MODULE})
      foreach(b ${KH_FP_BRANCHES_${f}})
        if(b STREQUAL "plain")
          set(m "")
        else()
          set(m _${b})
        endif()
        kh_cosim_in_make_test(${t}${m} kept)
        if(NOT kept)
          continue()
        endif()
        add_executable(${t}${m} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_fk5_cosim.cpp)
        target_compile_definitions(${t}${m} PRIVATE
          KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_FMT=${F}_FMT KH_FMT_H="${KH_CORE_${f}_HEADER}" KH_SYM=${F}
          KH_CYCLES=${KH_CORE_${f}_fk5_pipe_LATENCY} KH_II=${KH_CORE_${f}_fk5_pipe_II} KH_TEST_NAME=CosimFp${FN}Fk5Pipe)
        target_include_directories(${t}${m} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
        target_link_libraries(${t}${m} PRIVATE kh_hls GTest::gtest)
        kh_cosim(${t}${m} TOP ${top} SOURCES ${KH_CORE_${f}_fk5_pipe_SOURCES} VARGS ${KH_FP_VARGS_${b}})
      endforeach()
    endif()
    kh_cosim_in_make_test(cosim_fp_${f}_fk5_sched kept)
    if("fk5_sched" IN_LIST KH_CORE_${f}_VARIANTS AND kept)
      # the same closed form scheduled on 4 multipliers and 2 adders, one pose at a time
      set(t cosim_fp_${f}_fk5_sched)
      set(top ${KH_CORE_${f}_fk5_sched_MODULE})
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_fk5_cosim.cpp)
      target_compile_definitions(${t} PRIVATE
        KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_FMT=${F}_FMT KH_FMT_H="${KH_CORE_${f}_HEADER}" KH_SYM=${F}
        KH_CYCLES=${KH_CORE_${f}_fk5_sched_LATENCY} KH_II=${KH_CORE_${f}_fk5_sched_II} KH_TEST_NAME=CosimFp${FN}Fk5Sched)
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
      target_link_libraries(${t} PRIVATE kh_hls GTest::gtest)
      kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${f}_fk5_sched_SOURCES})
      # -O3, not kh_cosim's -O1: 10^5 poses of 62 to 72 cycles each; at -O1 fp64's take 126 s,
      # at -O3 30 s
      target_compile_options(${t} PRIVATE -O3)
    endif()
    # the same closed form modulo-scheduled at the spec's IIs (fk5_ii), units shared
    foreach(v ${KH_CORE_${f}_VARIANTS})
      # in `make test` fp24's (the seed's 24-bit format), whose points run the same binder as
      # every format's; the others' with KH_COSIM_ALL
      if(NOT v MATCHES "^fk5_ii[0-9]+$" OR (NOT f STREQUAL "fp24" AND NOT KH_COSIM_ALL))
        continue()
      endif()
      set(t cosim_fp_${f}_${v})
      set(top ${KH_CORE_${f}_${v}_MODULE})
      string(REPLACE "fk5_ii" "Fk5Ii" VN ${v})
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_fk5_cosim.cpp)
      target_compile_definitions(${t} PRIVATE
        KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_FMT=${F}_FMT KH_FMT_H="${KH_CORE_${f}_HEADER}" KH_SYM=${F}
        KH_CYCLES=${KH_CORE_${f}_${v}_LATENCY} KH_II=${KH_CORE_${f}_${v}_II}
        KH_TAKE_WAIT=${KH_CORE_${f}_${v}_TAKE_WAIT} KH_TEST_NAME=CosimFp${FN}${VN})
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d})
      target_link_libraries(${t} PRIVATE kh_hls GTest::gtest)
      kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${f}_${v}_SOURCES})
      target_compile_options(${t} PRIVATE -O3)
    endforeach()
  endforeach()
  # the floating-point DH chain's pipeline: two small robots with every kind of operation
  # (tests/cosim/robots) in fp32 and fp24, generated here, and seed 002's robot in fp32 (beside
  # its closed form), as cmake/rtl_gen.cmake generated it; the small robots also at II 2 and 13
  # on shared units (cosimulated in fp24)
  set(KH_FPDH_RTL_DIR ${KH_GEN_DIR}/fpdh_rtl)
  set(cov ${CMAKE_SOURCE_DIR}/tests/cosim/robots/fpdh_std.yaml ${CMAKE_SOURCE_DIR}/tests/cosim/robots/fpdh_mod.yaml)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -m rtl_gen fpdh --rtl --fmt ${CMAKE_SOURCE_DIR}/specs/fp/fp32.json
            ${CMAKE_SOURCE_DIR}/specs/fp/fp24.json --robot ${cov} --ii 2 13 --out ${KH_FPDH_RTL_DIR}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rtl_gen fpdh --rtl failed (${rc})")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cov})
  foreach(tag fpdh_std_fp32 fpdh_mod_fp32 fpdh_std_fp24 fpdh_mod_fp24)
    include(${KH_FPDH_RTL_DIR}/${tag}/manifest.cmake)
  endforeach()
  foreach(tag fpdh_std_fp32 fpdh_mod_fp32 fpdh_std_fp24 fpdh_mod_fp24 sanchez5_fp32)
    set(d ${KH_CORE_${tag}_DIR})
    set(t cosim_fpdh_${tag})
    kh_cosim_in_make_test(${t} kept)
    if(NOT kept)
      continue()
    endif()
    set(top ${KH_CORE_${tag}_pipe_MODULE})
    add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_dh_cosim.cpp)
    target_compile_definitions(${t} PRIVATE KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_NJ=${KH_CORE_${tag}_P_n_joints}
      KH_FPDH_JSON="${d}/${KH_CORE_${tag}_CONFIG}" KH_CYCLES=${KH_CORE_${tag}_pipe_LATENCY} KH_II=1
      KH_TEST_NAME=CosimFpDh_${tag})
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim)
    target_link_libraries(${t} PRIVATE kh_hls kh_dh_host GTest::gtest)
    kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${tag}_pipe_SOURCES})
  endforeach()
  # and the points of fp32p's dh_ii (specs/fp/fp32p.json), as cmake/rtl_gen.cmake generated them:
  # the test robots' builder on binary32 units, in `make test-long`
  foreach(tag puma560_fp32p panda_fp32p)
    foreach(v ${KH_CORE_${tag}_VARIANTS})
      if(v MATCHES "^ii[0-9]+$")
        list(APPEND KH_COSIM_LONG_ONLY cosim_fpdh_${tag}_${v})
      endif()
    endforeach()
  endforeach()
  foreach(tag fpdh_std_fp24 fpdh_mod_fp24 puma560_fp32p panda_fp32p)
    foreach(v ${KH_CORE_${tag}_VARIANTS})
      if(NOT v MATCHES "^ii[0-9]+$")
        continue()
      endif()
      set(d ${KH_CORE_${tag}_DIR})
      set(t cosim_fpdh_${tag}_${v})
      kh_cosim_in_make_test(${t} kept)
      if(NOT kept)
        continue()
      endif()
      set(top ${KH_CORE_${tag}_${v}_MODULE})
      add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_fp_dh_cosim.cpp)
      target_compile_definitions(${t} PRIVATE KH_VTOP=V${top} KH_VTOP_H="V${top}.h" KH_NJ=${KH_CORE_${tag}_P_n_joints}
        KH_FPDH_JSON="${d}/${KH_CORE_${tag}_CONFIG}" KH_CYCLES=${KH_CORE_${tag}_${v}_LATENCY}
        KH_II=${KH_CORE_${tag}_${v}_II} KH_TAKE_WAIT=${KH_CORE_${tag}_${v}_TAKE_WAIT} KH_TEST_NAME=CosimFpDh_${tag}_${v})
      target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim)
      target_link_libraries(${t} PRIVATE kh_hls kh_dh_host GTest::gtest)
      kh_cosim(${t} TOP ${top} SOURCES ${KH_CORE_${tag}_${v}_SOURCES})
      target_compile_options(${t} PRIVATE -O3)
    endforeach()
  endforeach()
  # the bus wrappers (rtl_gen/wrap/axi.py) and the driver on the simulated device: one core of
  # every kind (CORDIC cv/cr/hv, floating-point binary and unary operators, seed 002's kernel, the
  # biped IK, the DH chain in CORDIC and CFR-CORDIC), pipelined and folded, items of 1 to 14 words
  # the floating-point DH chain's wrapper: from the chain generated above (its own directory, so
  # that each generator run keeps its own kh_axi_regs.h banner)
  execute_process(COMMAND ${Python3_EXECUTABLE} -m rtl_gen axi ${KH_CORE_fpdh_mod_fp24_DIR}
                  --out ${KH_GEN_DIR}/axi_fpdh WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rtl_gen axi (fpdh) failed (${rc})")
  endif()
  include(${KH_GEN_DIR}/axi_fpdh/wrappers.cmake)
  # core; variant; items; the model of its items; its context: PTR (the configuration), FP:<op>
  # (KH_OP of the operator), FK5, CFR or FPDH
  foreach(pair "cv16;pipe;3000;kh_model_cordic;PTR" "cv16;fold;500;kh_model_cordic;PTR"
               "fp64;mul;3000;kh_model_fp;FP:2" "sanchez5_d12;pipe;2000;kh_model_dh;PTR"
               "cr32;fold;300;kh_model_cordic;PTR" "hv8;pipe;3000;kh_model_cordic;PTR"
               "fp24;sin;2000;kh_model_fp;FP:3" "fp24;fk5_sched;200;kh_model_fk5;FK5"
               "ik8;fold;100;kh_model_biped;PTR" "ur5_d12;cfr;2000;kh_model_dh_cfr;CFR"
               "fpdh_mod_fp24;pipe;2000;kh_model_fpdh;FPDH")
    list(GET pair 0 core)
    list(GET pair 1 variant)
    list(GET pair 2 items)
    list(GET pair 3 model)
    list(GET pair 4 ctx)
    set(mod ${KH_CORE_${core}_${variant}_MODULE})
    set(w ${KH_AXI_${mod}_NAME})
    set(d ${KH_AXI_${mod}_DIR})
    set(sym ${KH_CORE_${core}_SYMBOL})
    string(REGEX REPLACE "^kh_axi_" "" x ${w})
    set(t cosim_axi_${x})
    if(ctx MATCHES "^FP:([0-9])$")
      set(ctx_defs KH_FP_FMT=${sym}_FMT KH_FP_OP=${CMAKE_MATCH_1})
    elseif(ctx STREQUAL "FK5" OR ctx STREQUAL "CFR")
      set(ctx_defs KH_${ctx}_SYM=${sym})
    elseif(ctx STREQUAL "FPDH")
      set(ctx_defs "KH_FPDH_JSON=\"${KH_CORE_${core}_DIR}/${KH_CORE_${core}_CONFIG}\"")
    else()
      set(ctx_defs "KH_MODEL_CTX=&${sym}")
    endif()
    add_executable(${t} ${CMAKE_SOURCE_DIR}/tests/cosim/test_axi.cpp)
    target_compile_definitions(${t} PRIVATE KH_VAXI=V${w} KH_VAXI_H="V${w}.h"
      KH_AXI_H="${w}.h" KH_SYM_PREFIX=${KH_AXI_${mod}_SYMBOL} KH_CFG_H="${KH_CORE_${core}_HEADER}" KH_MODEL=${model}
      ${ctx_defs} KH_ITEMS=${items} KH_TEST_NAME=CosimAxi_${x})
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/cosim ${d} ${KH_CORE_${core}_DIR})
    target_link_libraries(${t} PRIVATE kh_driver_sim kh_dh_host GTest::gtest)
    kh_cosim(${t} TOP ${w} SOURCES ${d}/${w}.v VARGS -y ${KH_CORE_${core}_DIR})
  endforeach()
  kh_cosim_verilate_all()
  # the synthesized add/subtract body (Yosys $alu) == the simulated one, every width, every core
  find_program(KH_YOSYS yosys REQUIRED)
  add_test(NAME rtl_addsub_equiv COMMAND bash ${CMAKE_SOURCE_DIR}/tests/rtl/addsub_equiv.sh ${KH_GEN_DIR}/dh)
  set_tests_properties(rtl_addsub_equiv PROPERTIES LABELS "cosim")
  # the synthesis flow's parser takes every generated file the cosimulations' Verilator takes
  add_test(NAME rtl_yosys_reads_every_generated_file
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/lint_rtl.py --yosys-only --yosys ${KH_YOSYS}
                   --gen ${KH_GEN_DIR})
  set_tests_properties(rtl_yosys_reads_every_generated_file PROPERTIES LABELS "cosim")
  # units taking one value at one delay keep a register each through Yosys (rtl_gen/kernels/fp/flow.py)
  add_test(NAME rtl_fp_flow_shared_operand_has_a_register_per_unit_after_yosys
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/rtl/check_fp_flow_copies.py ${KH_YOSYS}
                   ${KH_GEN_DIR}/fp ${KH_GEN_DIR}/fpdh)
  set_tests_properties(rtl_fp_flow_shared_operand_has_a_register_per_unit_after_yosys PROPERTIES LABELS "cosim")
  # make report's one parser of the cosimulations' output reads every program's lines
  add_test(NAME report_reads_every_cosim_programs_counts_latency_and_ii
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/cosim/check_report_parse.py ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(report_reads_every_cosim_programs_counts_latency_and_ii PROPERTIES LABELS "cosim")
endif()
# the HLS-subset checker of make lint: each planted violation found, hls/ clean
add_test(NAME lint_hls_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/lint/test_hls_check.py
         ${CMAKE_SOURCE_DIR} ${CMAKE_C_COMPILER})
# (label "scripts", as the sweep's below: Python, nothing for the sanitizer build's `-L unit` run to
# see, so it runs in the release tree only)
set_tests_properties(lint_hls_check PROPERTIES LABELS "scripts")
# the generator's constant tables (every family, generated into a temporary directory) against
# mpmath and the robot files: tests/gen, pytest
add_test(NAME rtl_gen_pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/gen
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# (label "gen": the release tree runs it, the sanitizer build's `-L unit` run need not)
set_tests_properties(rtl_gen_pytest PROPERTIES LABELS "gen" ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}")
# the synthesis sweep (scripts/pareto.py) and synth.py's II choice, with fake syntheses on a tree
# of small generated cores; the build venv's python, which has Dask distributed (scripts/deps.sh)
set(KH_VENV_PYTHON ${CMAKE_SOURCE_DIR}/build/venv/bin/python)
foreach(t IN ITEMS "pareto_front_is_the_points_no_other_beats_on_lut4_and_results_per_s:FrontTest"
                   "synth_ii_takes_the_variant_of_that_ii_and_exits_2_without_one:SelectTest"
                   "pareto_rerun_with_unchanged_fingerprints_synthesizes_nothing:CacheTest"
                   "pareto_report_shows_kept_points_only_while_fingerprints_match:ReportTest"
                   "pareto_points_run_as_tasks_of_a_dask_localcluster:DaskTest"
                   "synth_wrapper_tree_is_the_xor_of_every_output_bit:WrapperTest")
  string(REPLACE ":" ";" t "${t}")
  list(GET t 0 name)
  list(GET t 1 case)
  add_test(NAME ${name} COMMAND ${KH_VENV_PYTHON} -m unittest -v test_pareto.${case}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/synth)
  set_tests_properties(${name} PROPERTIES LABELS "scripts" TIMEOUT 120)
endforeach()
# the generator's floating-point spec: bad values refused; round_stages' cycle per operator
add_test(NAME rtl_gen_fp_spec COMMAND bash ${CMAKE_SOURCE_DIR}/tests/rtl/fp_spec.sh ${Python3_EXECUTABLE}
         ${CMAKE_SOURCE_DIR})
include(${CMAKE_SOURCE_DIR}/tests/robots/robots.cmake)

# seed 002's closed form in floating point against the exact pose (MPFR) and the DH chain
add_executable(test_fp_fk5 ${CMAKE_SOURCE_DIR}/tests/kernels/test_fp_fk5.cpp)
target_include_directories(test_fp_fk5 PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_link_libraries(test_fp_fk5 PRIVATE kh_hls kh_robot Eigen3::Eigen GTest::gtest_main ${KH_MPFR_LIB} ${KH_GMP_LIB})
gtest_discover_tests(test_fp_fk5 PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# DH forward kinematics: C model vs the Eigen reference, built-in robots (compiled headers) and
# random robots (generated here at configure time, loaded at run time).
set(KH_DH_RANDOM_DIR ${KH_GEN_DIR}/dh_random)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/kernels/gen_random_robots.py --count 60
          --seed 2026 --arith ${CMAKE_SOURCE_DIR}/specs/dh/d32.json --out ${KH_DH_RANDOM_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "random robots for the DH tests: generation failed (${rc})")
endif()
# every compiled DH kernel (robot, arithmetic spec, configuration), and those with a CFR-CORDIC core
set(inc "")
set(inc_cfr "")
foreach(k ${KH_CORES_dh})
  set(entry "${KH_CORE_${k}_P_robot}, ${KH_CORE_${k}_P_arith}, ${KH_CORE_${k}_SYMBOL}")
  string(APPEND inc "#include \"${KH_CORE_${k}_HEADER}\"\nKH_DH_KERNEL(${entry})\n")
  if("cfr" IN_LIST KH_CORE_${k}_VARIANTS)
    string(APPEND inc_cfr "#include \"${KH_CORE_${k}_HEADER}\"\nKH_DH_CFR_KERNEL(${entry})\n")
  endif()
endforeach()
file(WRITE ${KH_GEN_DIR}/dh/dh_kernels.inc.tmp "${inc}")
configure_file(${KH_GEN_DIR}/dh/dh_kernels.inc.tmp ${KH_GEN_DIR}/dh/dh_kernels.inc COPYONLY)
file(WRITE ${KH_GEN_DIR}/dh/dh_cfr_kernels.inc.tmp "${inc_cfr}")
configure_file(${KH_GEN_DIR}/dh/dh_cfr_kernels.inc.tmp ${KH_GEN_DIR}/dh/dh_cfr_kernels.inc COPYONLY)

# the floating-point DH chain: configurations of the built-in and the random robots in the seed
# formats, generated here, read at run time
set(KH_FPDH_GEN_DIR ${KH_GEN_DIR}/fpdh_cfg)
file(GLOB KH_DH_RANDOM_ROBOTS ${KH_DH_RANDOM_DIR}/rand_*.yaml)
execute_process(
  COMMAND ${Python3_EXECUTABLE} -m rtl_gen fpdh --fmt ${CMAKE_SOURCE_DIR}/specs/fp/fp64.json
          ${CMAKE_SOURCE_DIR}/specs/fp/fp43.json ${CMAKE_SOURCE_DIR}/specs/fp/fp32.json ${CMAKE_SOURCE_DIR}/specs/fp/fp24.json
          --robot ${KH_ROBOT_FILES} ${KH_DH_RANDOM_ROBOTS} --out ${KH_FPDH_GEN_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rtl_gen fpdh failed (${rc})")
endif()
add_executable(test_fp_dh ${CMAKE_SOURCE_DIR}/tests/kernels/test_fp_dh.cpp)
target_include_directories(test_fp_dh PRIVATE ${CMAKE_SOURCE_DIR}/host/ref)
target_compile_definitions(test_fp_dh PRIVATE KH_DH_RANDOM_DIR="${KH_DH_RANDOM_DIR}" KH_FPDH_GEN_DIR="${KH_FPDH_GEN_DIR}"
  KH_ROBOT_SPEC_DIR="${CMAKE_SOURCE_DIR}/specs/robots")
target_link_libraries(test_fp_dh PRIVATE kh_dh_host kh_robot Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(test_fp_dh PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_dh_fk ${CMAKE_SOURCE_DIR}/tests/kernels/test_dh_fk.cpp)
target_include_directories(test_dh_fk PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/dh)
target_compile_definitions(test_dh_fk PRIVATE KH_DH_RANDOM_DIR="${KH_DH_RANDOM_DIR}" KH_DH_GEN_DIR="${KH_GEN_DIR}/dh")
target_link_libraries(test_dh_fk PRIVATE kh_dh_host kh_robot GTest::gtest_main)
gtest_discover_tests(test_dh_fk PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_dh_cfr ${CMAKE_SOURCE_DIR}/tests/kernels/test_dh_cfr.cpp)
target_include_directories(test_dh_cfr PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${KH_GEN_DIR}/dh)
target_link_libraries(test_dh_cfr PRIVATE kh_dh_host kh_robot GTest::gtest_main)
gtest_discover_tests(test_dh_cfr PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
