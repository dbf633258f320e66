# The `tras` command.
file(GLOB TRAS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(tras_cli STATIC ${TRAS_CLI_SOURCES} format.cpp)
target_include_directories(tras_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_cli PUBLIC tras_rig tras_identify tras_excite tras_export tras_report tras_cluster tras_engine tras_config tras_sim tras_model CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE tras_warnings)
add_executable(tras main.cpp)
target_link_libraries(tras PRIVATE tras_cli tras_warnings)
set_target_properties(tras PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
