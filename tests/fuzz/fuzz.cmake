# libFuzzer targets (make fuzz; a clang build of their own, build/fuzz, KH_FUZZ=ON): the CLI's input
# reader, the robot-file loader, the floating-point and fixed-point C models, the driver, each under ASan and
# UBSan. Seed corpora are in tests/fuzz/corpus/<target>/.
set(KH_FUZZ_DIR ${CMAKE_SOURCE_DIR}/tests/fuzz)
set(KH_FUZZ_TARGETS fuzz_csv fuzz_robot fuzz_fp fuzz_models fuzz_driver)

add_executable(fuzz_csv ${KH_FUZZ_DIR}/fuzz_csv.cpp ${CMAKE_SOURCE_DIR}/host/cli/csv.cpp)
target_include_directories(fuzz_csv PRIVATE ${CMAKE_SOURCE_DIR}/host/cli)

add_executable(fuzz_robot ${KH_FUZZ_DIR}/fuzz_robot.cpp)
target_link_libraries(fuzz_robot PRIVATE kh_robot)

add_executable(fuzz_fp ${KH_FUZZ_DIR}/fuzz_fp.cpp)
target_link_libraries(fuzz_fp PRIVATE kh_hls)

add_executable(fuzz_models ${KH_FUZZ_DIR}/fuzz_models.cpp)
target_include_directories(fuzz_models PRIVATE ${CMAKE_SOURCE_DIR}/tests/accuracy)
target_link_libraries(fuzz_models PRIVATE kh_hls)

add_executable(fuzz_driver ${KH_FUZZ_DIR}/fuzz_driver.cpp)
target_link_libraries(fuzz_driver PRIVATE kh_driver)

foreach(t ${KH_FUZZ_TARGETS})
  target_compile_options(${t} PRIVATE ${KH_STRICT_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
