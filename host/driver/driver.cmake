# libkinhls (host/driver/kinhls.h): the C99 device layer and the C models of one item, compiled
# with the HLS subset's strict warnings; kh_driver_sim adds the simulated device's header.
add_library(kh_driver STATIC ${CMAKE_SOURCE_DIR}/host/driver/kinhls.c ${CMAKE_SOURCE_DIR}/host/driver/kh_models.c
            ${CMAKE_SOURCE_DIR}/host/driver/kh_models_fp.c ${CMAKE_SOURCE_DIR}/host/driver/kh_bus_uio.c
            ${CMAKE_SOURCE_DIR}/host/driver/kh_kernels.c ${CMAKE_SOURCE_DIR}/host/driver/kh_kernels_fp.c
            ${CMAKE_SOURCE_DIR}/host/driver/kh_kernels_double.c)
target_include_directories(kh_driver PUBLIC ${CMAKE_SOURCE_DIR}/host/driver ${KH_AXI_DIR})
target_link_libraries(kh_driver PUBLIC kh_hls)
target_compile_options(kh_driver PRIVATE ${KH_STRICT_FLAGS})
set_target_properties(kh_driver PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_library(kh_driver_sim INTERFACE)
target_include_directories(kh_driver_sim INTERFACE ${CMAKE_SOURCE_DIR}/host/driver/sim)
target_link_libraries(kh_driver_sim INTERFACE kh_driver)
