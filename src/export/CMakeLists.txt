# Gain export: one in-memory gain set -> JSON (tras-gains/1), .mat (matio), .m, C header; verify.
# Uses the engine's design and discretisation (engine/gains) so that what is exported is exactly
# what the engine simulates, and the runtime's gain-file loader to verify.
file(GLOB TRAS_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The bring-up and Simulink docs, compiled in for the README written next to the exports.
set(TRAS_DOCS_FOR_README ${PROJECT_SOURCE_DIR}/docs/rig-bringup.md
                         ${PROJECT_SOURCE_DIR}/docs/simulink-dilqrc.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TRAS_DOCS_FOR_README})
file(READ ${PROJECT_SOURCE_DIR}/docs/rig-bringup.md TRAS_RIG_BRINGUP_DOC)
file(READ ${PROJECT_SOURCE_DIR}/docs/simulink-dilqrc.md TRAS_SIMULINK_DILQRC_DOC)
configure_file(docs_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/docs_text.cpp @ONLY)
add_library(tras_export STATIC ${TRAS_EXPORT_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/docs_text.cpp)
target_include_directories(tras_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_export PUBLIC tras_engine tras_config tras_control tras_runtime_gainfile
                      PkgConfig::MATIO nlohmann_json::nlohmann_json PRIVATE tras_warnings)
