# Figures (gnuplot subprocess) and run reports (Markdown, self-contained HTML) from run
# directories on disk, read through src/results (the run directory contract).
file(GLOB TRAS_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The campaign dashboard's script and style, compiled in (dashboard_assets.cpp.in).
set(TRAS_DASHBOARD_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.js
                          ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.css)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TRAS_DASHBOARD_ASSETS})
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.js TRAS_DASHBOARD_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.css TRAS_DASHBOARD_CSS)
configure_file(dashboard_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cpp @ONLY)
add_library(tras_report STATIC ${TRAS_REPORT_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/dashboard_assets.cpp)
target_include_directories(tras_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_report PUBLIC tras_results tras_util PRIVATE nlohmann_json::nlohmann_json
                      tras_warnings)
