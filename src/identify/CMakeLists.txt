# System identification: recorded data (CSV, MAT via matio), static and dynamic fits (Ceres).
# Every Ceres-templated cost function lives in its own .cpp (static_fit.cpp, dynamic_fit.cpp).
file(GLOB TRAS_IDENTIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_identify STATIC ${TRAS_IDENTIFY_SOURCES})
target_include_directories(tras_identify PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_identify PUBLIC tras_results tras_config tras_model tras_sim
                      nlohmann_json::nlohmann_json PRIVATE Ceres::ceres PkgConfig::MATIO
                      tras_warnings)
