# The one place that parses and validates input files (model files, scenarios, campaigns, MAT v5).
file(GLOB TRAS_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_config STATIC ${TRAS_CONFIG_SOURCES})
target_include_directories(tras_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_config PUBLIC tras_model tras_sim tras_control yaml-cpp
                      PRIVATE ZLIB::ZLIB tras_warnings)
