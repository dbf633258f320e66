# Reports: figures (gnuplot), report.md / report.html, the `tras report` command; the HTML test
# opens the report in headless Chromium (skipped where it is absent).
find_package(ZLIB REQUIRED)  # PNG decoding in the tests (zlib1g-dev comes with libmatio-dev)
file(GLOB TRAS_report_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TRAS_report_TESTS})
  get_filename_component(name ${src} NAME_WE)
  tras_add_test(report_${name} ${src})
  target_link_libraries(report_${name} PRIVATE tras_report nlohmann_json::nlohmann_json ZLIB::ZLIB)
endforeach()
if(TARGET report_test_report_cli)
  add_dependencies(report_test_report_cli tras)
  target_compile_definitions(report_test_report_cli PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
endif()
