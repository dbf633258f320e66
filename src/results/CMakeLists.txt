# The run directory as a versioned contract (tras-run/1): manifest, file and column names,
# writers that take simulation and metric values, and the readers report and export use.
file(GLOB TRAS_RESULTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_results STATIC ${TRAS_RESULTS_SOURCES})
target_include_directories(tras_results PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tras_results PRIVATE TRAS_VERSION="${PROJECT_VERSION}")
target_link_libraries(tras_results PUBLIC tras_control tras_sim tras_metrics tras_runtime_gainfile
                      tras_util nlohmann_json::nlohmann_json PRIVATE tras_warnings)
