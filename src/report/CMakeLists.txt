# Figures (gnuplot subprocess) and run reports (Markdown, self-contained HTML) from run
# directories on disk, read through src/results (the run directory contract).
file(GLOB TRAS_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tras_report STATIC ${TRAS_REPORT_SOURCES})
target_include_directories(tras_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_report PUBLIC tras_results tras_util PRIVATE nlohmann_json::nlohmann_json
                      tras_warnings)
