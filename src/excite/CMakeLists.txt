# Excitation design (`tras excite`): PRBS, chirp and multisine signals with limits, written as
# CSV, MAT (matio; read back through config/mat_v5) and the scenario that simulates them.
file(GLOB TRAS_EXCITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_excite STATIC ${TRAS_EXCITE_SOURCES})
target_include_directories(tras_excite PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_excite PUBLIC tras_config tras_sim tras_util
                      PRIVATE PkgConfig::MATIO yaml-cpp tras_warnings)
