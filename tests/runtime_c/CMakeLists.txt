# The C runtime's own tests (against Eigen and known eigenvalues; the C sources compiled as C99).
file(GLOB TRAS_runtime_c_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_runtime_c_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(runtime_c_${name} ${src})
  target_link_libraries(runtime_c_${name} PRIVATE tras_runtime_c tras_runtime tras_control Eigen3::Eigen)
  target_compile_definitions(runtime_c_${name} PRIVATE TRAS_C_COMPILER="${CMAKE_C_COMPILER}")
endforeach()
