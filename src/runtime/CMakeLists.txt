# The discrete controller step (DILQRC, CCPIDC) shared by the engine and the rig. Header-only,
# standard library only: nothing in the project, no third-party dependency.
add_library(tras_runtime INTERFACE)
target_include_directories(tras_runtime INTERFACE ${PROJECT_SOURCE_DIR}/src)

# Gain-file loading for the rig (tras-gains JSON: strict reader, SHA-256 checksum, validation).
# Standard library only (and the C runtime's stability check, src/runtime_c); used at init,
# never inside a step.
add_library(tras_runtime_gainfile STATIC gain_file.cpp json.cpp sha256.cpp)
target_link_libraries(tras_runtime_gainfile PUBLIC tras_runtime PRIVATE tras_runtime_c tras_warnings)
