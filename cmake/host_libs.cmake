# Host libraries the CLI and the tests share: the robot-file loader (docs/robot_files.md) and the
# run-time DH kernel configuration reader.
find_package(yaml-cpp REQUIRED)
# Debian's liborocos-kdl-dev config defines no imported target, only orocos_kdl_LIBRARIES
# (= the plain library name orocos-kdl) and orocos_kdl_INCLUDE_DIRS (Eigen's; KDL's own headers
# are in /usr/include/kdl).
find_package(orocos_kdl REQUIRED)

add_library(kh_robot STATIC ${CMAKE_SOURCE_DIR}/host/robot/kh_robot.cpp)
target_include_directories(kh_robot PUBLIC ${CMAKE_SOURCE_DIR}/host/robot)
target_compile_definitions(kh_robot PRIVATE KH_ROBOT_DIR="${CMAKE_SOURCE_DIR}/specs/robots")
target_link_libraries(kh_robot PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_options(kh_robot PRIVATE ${KH_STRICT_FLAGS})

add_library(kh_dh_host STATIC ${CMAKE_SOURCE_DIR}/host/dh/kh_dh_config.cpp ${CMAKE_SOURCE_DIR}/host/dh/kh_fp_dh_config.cpp
  ${CMAKE_SOURCE_DIR}/host/cli/json.cpp)
target_include_directories(kh_dh_host PUBLIC ${CMAKE_SOURCE_DIR}/host/dh ${CMAKE_SOURCE_DIR}/host/cli)
target_link_libraries(kh_dh_host PUBLIC kh_hls)
target_compile_options(kh_dh_host PRIVATE ${KH_STRICT_FLAGS})


# MPFR (and GMP under it): the floating-point reference, host/ref/kh_ref_fp.hpp.
find_library(KH_MPFR_LIB mpfr REQUIRED)
find_library(KH_GMP_LIB gmp REQUIRED)
