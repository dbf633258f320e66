# The C99 runtime (DILQRC, CCPIDC steps; stability check; loader of the exported C header).
# Only math.h and string.h; no heap. -ffp-contract=off: no fused multiply-add, so the C step's
# results equal the C++ step's (src/runtime, compiled without contraction: x86-64 baseline has
# no FMA, and ISO -std modes do not contract) bit for bit.
add_library(tras_runtime_c STATIC tras_dilqrc.c tras_ccpidc.c tras_stability.c)
set_target_properties(tras_runtime_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON OUTPUT_NAME tras_runtime_c)
target_include_directories(tras_runtime_c PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include/tras>)
target_compile_options(tras_runtime_c PRIVATE -Wall -Wextra -Werror -pedantic -ffp-contract=off)
target_link_libraries(tras_runtime_c PUBLIC m)
