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
# verilates each <module> (as V<module>) into the executable <test> (already added, with its
# harness source), links
# the shared runtime and registers the test, run with ARGS, under the label "cosim". COST orders
# a parallel ctest run before it has timings of its own: a long test given one starts early.
function(kh_cosim target)
  cmake_parse_arguments(V "" "COST" "TOP;SOURCES;ARGS;VARGS" ${ARGN})
  foreach(top ${V_TOP})  # one model per top module, each with its own prefix
    verilate(${target} SOURCES ${V_SOURCES} TOP_MODULE ${top} PREFIX V${top} ${KH_VERILATE_TRACE}
             VERILATOR_ARGS -Wall --x-assign unique --x-initial unique ${V_VARGS})
  endforeach()
  get_target_property(srcs ${target} SOURCES)
  list(FILTER srcs EXCLUDE REGEX "/include/verilated[a-z_]*\\.cpp$")
  set_target_properties(${target} PROPERTIES SOURCES "${srcs}")
  target_link_libraries(${target} PRIVATE kh_verilated)
  target_precompile_headers(${target} REUSE_FROM kh_verilated)
  # every model at -O1: its generated C++ compiles in about half the time of -O3, and the
  # cosimulations' vector counts run in seconds either way
  target_compile_options(${target} PRIVATE -O1)
  add_test(NAME ${target} COMMAND ${target} ${V_ARGS})
  set_tests_properties(${target} PROPERTIES LABELS "cosim")
  if(V_COST)
    set_tests_properties(${target} PROPERTIES COST ${V_COST})
  endif()
endfunction()
