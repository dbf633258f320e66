# One GoogleTest executable per tests/excite/test_*.cpp.
file(GLOB TRAS_excite_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_excite_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(excite_${name} ${src})
  target_link_libraries(excite_${name} PRIVATE tras_excite)
endforeach()
# The chain excite -> simulate -> identify runs the tras binary.
add_dependencies(excite_test_chain tras)
target_compile_definitions(excite_test_chain PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
target_link_libraries(excite_test_chain PRIVATE nlohmann_json::nlohmann_json)
