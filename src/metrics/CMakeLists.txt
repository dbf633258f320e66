# Step, tracking and control-effort metrics (standard library only).
add_library(tras_metrics STATIC ${CMAKE_CURRENT_SOURCE_DIR}/metrics.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/scan.cpp)
target_include_directories(tras_metrics PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_metrics PRIVATE tras_warnings)
