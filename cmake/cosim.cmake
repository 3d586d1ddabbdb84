# Verilated cosimulation tests: one runtime library for every model, tracing on request.
#
# verilate() compiles Verilator's runtime (verilated.cpp, verilated_threads.cpp and, with TRACE,
# verilated_vcd_c.cpp) into every target that calls it: with some 60 models that was a quarter
# of a clean build's compile time. Here the runtime is compiled once, with the same VM_*
# settings as the models, and each model's own copy is taken out of its sources.
#
# Tracing adds the model's *__Trace*.cpp files (about a fifth of its generated C++), and only
# `--trace FILE` uses it, so it is an option: configure with -DKH_TRACE=ON to write VCDs.
option(KH_TRACE "Verilate the cosimulations with VCD tracing (for --trace FILE)" OFF)

find_package(verilator REQUIRED HINTS /usr/share/verilator)
find_package(Threads REQUIRED)

set(_kh_vl ${VERILATOR_ROOT}/include)
set(_kh_vl_srcs ${_kh_vl}/verilated.cpp ${_kh_vl}/verilated_threads.cpp)
if(KH_TRACE)
  set(KH_VM_TRACE 1)
  set(KH_VERILATE_TRACE TRACE)
  list(APPEND _kh_vl_srcs ${_kh_vl}/verilated_vcd_c.cpp)
else()
  set(KH_VM_TRACE 0)
  set(KH_VERILATE_TRACE "")
endif()
add_library(kh_verilated STATIC ${_kh_vl_srcs})
target_include_directories(kh_verilated PUBLIC ${_kh_vl} ${_kh_vl}/vltstd)
# the values verilate() gives each model (it defines them on the model's target as well)
target_compile_definitions(kh_verilated PRIVATE VM_COVERAGE=0 VM_SC=0 VM_TRACE=${KH_VM_TRACE}
                           VM_TRACE_VCD=${KH_VM_TRACE} VM_TRACE_FST=0)
target_link_libraries(kh_verilated PUBLIC Threads::Threads PRIVATE GTest::gtest)
# The headers that every model file and every harness includes, parsed once for all of them:
# verilated.h alone costs about a second of compile per file, and a clean build compiles some
# 950 generated model files. The cosimulations reuse this one precompiled header; GCC accepts
# it beside their own -D and -O1 (it checks with -Winvalid-pch, which CMake passes).
target_precompile_headers(kh_verilated PRIVATE <verilated.h> <gtest/gtest.h>)

# kh_cosim(<test> TOP <module>... SOURCES <verilog>... [VARGS <verilator options>...]
#          [ARGS <harness options>...] [COST <c>]):
# registers the test <test> (an executable already added, with its harness source), run with
# ARGS under the label "cosim", and links the shared runtime. COST orders a parallel ctest run
# before it has timings of its own: a long test given one starts early. Each <module> is
# verilated (as V<module>) into <test> by kh_cosim_verilate_all(), called once after the last
# kh_cosim: verilate() runs Verilator at configure time, one model after the other (53 of the
# 97 s of a fresh configure with some 120 models), so those runs are made first, side by side.
function(kh_cosim target)
  cmake_parse_arguments(V "" "COST" "TOP;SOURCES;ARGS;VARGS" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY KH_COSIM_TARGETS ${target})
  set_property(GLOBAL PROPERTY KH_COSIM_${target}_TOP ${V_TOP})
  set_property(GLOBAL PROPERTY KH_COSIM_${target}_SOURCES ${V_SOURCES})
  set_property(GLOBAL PROPERTY KH_COSIM_${target}_VARGS ${V_VARGS})
  target_link_libraries(${target} PRIVATE kh_verilated)
  target_precompile_headers(${target} REUSE_FROM kh_verilated)
  # every model at -O1: its generated C++ compiles in about half the time of -O3, and the
  # cosimulations' vector counts run in seconds either way (set here, so that a caller's own
  # -O3 after kh_cosim comes later on the command line and wins)
  target_compile_options(${target} PRIVATE -O1)
  add_test(NAME ${target} COMMAND ${target} ${V_ARGS})
  set_tests_properties(${target} PROPERTIES LABELS "cosim")
  if(V_COST)
    set_tests_properties(${target} PROPERTIES COST ${V_COST})
  endif()
endfunction()

# every model's Verilator options, before its own (kh_cosim's VARGS)
set(_kh_vflags -Wall --x-assign unique --x-initial unique)

# the command verilate() runs for <top> in <target> (verilator-config.cmake of Verilator 5:
# its order of options; VERILATOR_ARGS as kh_cosim_verilate_all passes them), and its directory
function(_kh_verilator_command target top vargs sources out_cmd out_dir)
  get_target_property(bin ${target} BINARY_DIR)
  set(dir ${bin}/CMakeFiles/${target}.dir/V${top}.dir)
  set(cmd ${VERILATOR_BIN} --compiler gcc --prefix V${top} --Mdir ${dir} --make cmake --top ${top})
  if(KH_TRACE)
    list(APPEND cmd --trace)
  endif()
  list(APPEND cmd --cc ${vargs} ${sources})
  set(${out_cmd} "${cmd}" PARENT_SCOPE)
  set(${out_dir} "${dir}" PARENT_SCOPE)
endfunction()

function(kh_cosim_verilate_all)
  get_property(targets GLOBAL PROPERTY KH_COSIM_TARGETS)
  # 1. the Verilator runs that are not current (their command differs from the one recorded in
  # the model's directory, as verilate() decides), in parallel, one line of arguments per run
  set(list_file ${CMAKE_BINARY_DIR}/kh_verilate_runs.txt)
  file(WRITE ${list_file} "")
  set(pending "")
  foreach(t ${targets})
    get_property(tops GLOBAL PROPERTY KH_COSIM_${t}_TOP)
    get_property(srcs GLOBAL PROPERTY KH_COSIM_${t}_SOURCES)
    get_property(vargs GLOBAL PROPERTY KH_COSIM_${t}_VARGS)
    foreach(top ${tops})
      _kh_verilator_command(${t} ${top} "${_kh_vflags};${vargs}" "${srcs}" cmd dir)
      set(prev "")
      if(EXISTS ${dir}/verilator_args.txt AND EXISTS ${dir}/V${top}_copy.cmake)
        file(READ ${dir}/verilator_args.txt prev)
      endif()
      if(NOT prev STREQUAL cmd)
        file(MAKE_DIRECTORY ${dir})
        string(REPLACE ";" "\t" line "${cmd}")
        file(APPEND ${list_file} "${line}\n")
        list(APPEND pending "${t}:${top}")
        set_property(GLOBAL PROPERTY KH_VCMD_${t}_${top} "${cmd}")
        set_property(GLOBAL PROPERTY KH_VDIR_${t}_${top} "${dir}")
      endif()
    endforeach()
  endforeach()
  list(LENGTH pending n)
  if(n GREATER 0)
    cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)
    message(STATUS "Verilator: ${n} models, ${jobs} at a time")
    execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/cmake/run_parallel.py ${list_file} ${jobs}
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "Verilator failed on a cosimulation model (above)")
    endif()
    # what verilate() would have recorded after its own run
    foreach(p ${pending})
      string(REPLACE ":" ";" p "${p}")
      list(GET p 0 t)
      list(GET p 1 top)
      get_property(cmd GLOBAL PROPERTY KH_VCMD_${t}_${top})
      get_property(dir GLOBAL PROPERTY KH_VDIR_${t}_${top})
      file(WRITE ${dir}/verilator_args.txt "${cmd}")
      configure_file(${dir}/V${top}.cmake ${dir}/V${top}_copy.cmake COPYONLY)
    endforeach()
  endif()
  # 2. verilate(), which finds each run current and adds the model's sources and build rules.
  # The code that runs once (constructors, initial blocks, the symbol table: Verilator's "slow"
  # files) at -Og (OPT_SLOW, after the target's -O1): half the compile time of -O1 for those
  # files (the Panda's CFR core: 13.1 s against 26.4), and unlike -O0 it keeps __OPTIMIZE__,
  # so the precompiled header stays valid.
  foreach(t ${targets})
    get_property(tops GLOBAL PROPERTY KH_COSIM_${t}_TOP)
    get_property(srcs GLOBAL PROPERTY KH_COSIM_${t}_SOURCES)
    get_property(vargs GLOBAL PROPERTY KH_COSIM_${t}_VARGS)
    foreach(top ${tops})  # one model per top module, each with its own prefix
      verilate(${t} SOURCES ${srcs} TOP_MODULE ${top} PREFIX V${top} ${KH_VERILATE_TRACE}
               VERILATOR_ARGS ${_kh_vflags} ${vargs} OPT_SLOW -Og)
      # a command of verilate()'s own that differs from _kh_verilator_command's ran serially again
      _kh_verilator_command(${t} ${top} "${_kh_vflags};${vargs}" "${srcs}" cmd dir)
      file(READ ${dir}/verilator_args.txt got)
      if(NOT got STREQUAL cmd)
        message(WARNING "kh_cosim: verilate() ran Verilator again for ${t}: its command is not _kh_verilator_command's")
      endif()
    endforeach()
    get_target_property(all ${t} SOURCES)
    list(FILTER all EXCLUDE REGEX "/include/verilated[a-z_]*\\.cpp$")
    set_target_properties(${t} PROPERTIES SOURCES "${all}")
  endforeach()
endfunction()
