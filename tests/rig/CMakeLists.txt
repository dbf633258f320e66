# The real-time rehearsal: protocol, timing statistics (unit tests); tras rig + tras plant on
# loopback (two processes, ~3 s each: RUN_SERIAL, label "realtime").
tras_add_test(rig_test_protocol test_protocol.cpp)
target_link_libraries(rig_test_protocol PRIVATE tras_rig)
tras_add_test(rig_test_timing test_timing.cpp)
target_link_libraries(rig_test_timing PRIVATE tras_rig)
# Two processes each, real time: serial, labelled (ctest -L realtime / -LE realtime).
add_executable(rig_test_loopback test_loopback.cpp)
target_link_libraries(rig_test_loopback PRIVATE GTest::gtest_main tras_warnings tras_export
                      tras_report tras_engine)
target_compile_definitions(rig_test_loopback PRIVATE TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TRAS_BINARY="$<TARGET_FILE:tras>")
target_include_directories(rig_test_loopback PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(rig_test_loopback tras)
gtest_discover_tests(rig_test_loopback TEST_PREFIX "rig_test_loopback." DISCOVERY_TIMEOUT 60
                     PROPERTIES RUN_SERIAL TRUE LABELS realtime TIMEOUT 120)
tras_add_test(rig_test_rig_cli test_rig_cli.cpp)
target_link_libraries(rig_test_rig_cli PRIVATE tras_rig tras_export)
add_dependencies(rig_test_rig_cli tras)
target_compile_definitions(rig_test_rig_cli PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
