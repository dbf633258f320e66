# Candidate evaluation: design -> runtime gains -> closed-loop run -> metrics.
file(GLOB TRAS_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_engine STATIC ${TRAS_ENGINE_SOURCES})
target_include_directories(tras_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_engine PUBLIC tras_results tras_config tras_control tras_sim tras_metrics
                      tras_runtime tras_runtime_gainfile tras_model tras_lanes tras_tuners TBB::tbb
                      nlohmann_json::nlohmann_json PRIVATE tras_warnings)
