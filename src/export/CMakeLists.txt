# Gain export: one in-memory gain set -> JSON (tras-gains/1), .mat (matio), .m, C header; verify.
# Uses the engine's design and discretisation (engine/gains) so that what is exported is exactly
# what the engine simulates, and the runtime's gain-file loader to verify.
file(GLOB TRAS_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_export STATIC ${TRAS_EXPORT_SOURCES})
target_include_directories(tras_export PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_export PUBLIC tras_engine tras_config tras_control tras_runtime_gainfile
                      PkgConfig::MATIO nlohmann_json::nlohmann_json PRIVATE tras_warnings)
