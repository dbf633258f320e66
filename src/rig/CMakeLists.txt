# The real-time rehearsal (tras rig / tras plant): UDP protocol, real-time loop, timing
# statistics, the plant served in real time; the I/O interface a user's rig driver implements.
file(GLOB TRAS_RIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_rig STATIC ${TRAS_RIG_SOURCES})
target_include_directories(tras_rig PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_rig PUBLIC tras_results tras_config tras_sim tras_model
                      tras_runtime tras_runtime_gainfile tras_util PRIVATE SUNDIALS::cvode_shared tras_warnings)
