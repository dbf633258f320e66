# One GoogleTest executable per tests/config/test_*.cpp.
file(GLOB TRAS_config_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_config_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(config_${name} ${src})
  target_link_libraries(config_${name} PRIVATE tras_config tras_engine tras_sim tras_model)
endforeach()
