# The robot-file loader (docs/robot_files.md), the Eigen DH reference and their tests.
# Included from tests/tests.cmake.
set(KH_ROBOT_TESTS ${CMAKE_SOURCE_DIR}/tests/robots)

add_executable(test_robot_loader ${KH_ROBOT_TESTS}/test_robot_loader.cpp)
target_compile_definitions(test_robot_loader PRIVATE KH_ROBOT_TEST_DIR="${KH_ROBOT_TESTS}")
target_link_libraries(test_robot_loader PRIVATE kh_robot GTest::gtest_main)
target_compile_options(test_robot_loader PRIVATE ${KH_STRICT_FLAGS})
gtest_discover_tests(test_robot_loader PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(test_dh_reference ${KH_ROBOT_TESTS}/test_dh_reference.cpp)
target_compile_definitions(test_dh_reference PRIVATE KH_ROBOT_TEST_DIR="${KH_ROBOT_TESTS}")
target_include_directories(test_dh_reference PRIVATE ${CMAKE_SOURCE_DIR}/host/ref ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_dh_reference PRIVATE kh_robot ${orocos_kdl_LIBRARIES} GTest::gtest_main)
target_compile_options(test_dh_reference PRIVATE ${KH_STRICT_FLAGS})
gtest_discover_tests(test_dh_reference PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# The Python loader (rtl_gen/robot.py) over the same files: same verdicts, same messages.
add_test(NAME robot_loader_python
         COMMAND ${Python3_EXECUTABLE} ${KH_ROBOT_TESTS}/check_python_loader.py ${KH_ROBOT_TESTS})
set_tests_properties(robot_loader_python PROPERTIES LABELS "unit" ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}")
