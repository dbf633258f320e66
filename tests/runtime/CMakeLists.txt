# One GoogleTest executable per tests/runtime/test_*.cpp.
file(GLOB TRAS_runtime_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_runtime_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(runtime_${name} ${src})
  target_link_libraries(runtime_${name} PRIVATE tras_runtime tras_runtime_gainfile)
endforeach()
