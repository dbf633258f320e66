# One GoogleTest executable per tests/util/test_*.cpp (the header-only helpers of src/util).
file(GLOB TRAS_util_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_util_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(util_${name} ${src})
  target_link_libraries(util_${name} PRIVATE tras_util)
endforeach()
