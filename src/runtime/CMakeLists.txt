# The discrete controller step (DILQRC, CCPIDC) shared by the engine and the rig. Header-only,
# standard library only: nothing in the project, no third-party dependency.
add_library(tras_runtime INTERFACE)
target_include_directories(tras_runtime INTERFACE ${PROJECT_SOURCE_DIR}/src)

# Gain-file loading for the rig (tras-gains JSON: strict reader, SHA-256 checksum, validation).
# Standard library only (and the C runtime's stability check, src/runtime_c); used at init,
# never inside a step.
add_library(tras_runtime_gainfile STATIC gain_file.cpp json.cpp sha256.cpp)
target_link_libraries(tras_runtime_gainfile PUBLIC tras_runtime PRIVATE tras_runtime_c tras_warnings)
# The clang fuzzing build (tests/fuzz): clang 14 with libstdc++ 12 rejects json.hpp's recursive
# Value in C++20 (constexpr vector of an incomplete type); the loader is C++17 code, built as such
# there (the gcc build is unchanged).
if(TRAS_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_target_properties(tras_runtime_gainfile PROPERTIES CXX_STANDARD 17)
endif()
