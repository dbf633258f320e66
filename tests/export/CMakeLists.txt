# One GoogleTest executable per tests/export/test_*.cpp.
file(GLOB TRAS_export_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_export_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(export_${name} ${src})
  target_link_libraries(export_${name} PRIVATE tras_export)
endforeach()
