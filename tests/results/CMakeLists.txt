# The run directory contract: every results writer against its reader, and the manifests the
# `tras` commands write.
file(GLOB TRAS_results_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_results_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(results_${name} ${src})
  target_link_libraries(results_${name} PRIVATE tras_results tras_engine)
endforeach()
if(TARGET results_test_run_manifests)
  add_dependencies(results_test_run_manifests tras)
  target_compile_definitions(results_test_run_manifests PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
endif()
