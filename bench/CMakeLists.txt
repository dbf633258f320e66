# Google Benchmark targets: open-loop run speed of the library against a hand-written
# reference loop, with a heap-allocation counter (global operator new replaced in the binary).
add_executable(tras_bench_sim bench_sim.cpp)
target_link_libraries(tras_bench_sim PRIVATE benchmark::benchmark tras_config tras_sim tras_model
                      tras_warnings)
target_compile_definitions(tras_bench_sim PRIVATE TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tras_bench_sim PRIVATE ${PROJECT_SOURCE_DIR})

# One plane's design (lqi + observer + c2d) against the cost of one simulation.
add_executable(tras_bench_design bench_design.cpp)
target_link_libraries(tras_bench_design PRIVATE benchmark::benchmark tras_control tras_warnings)

# One complete candidate evaluation (design + 30 s closed loop + metrics) and its parts.
add_executable(tras_bench_engine bench_engine.cpp)
target_link_libraries(tras_bench_engine PRIVATE benchmark::benchmark tras_engine tras_warnings)
target_compile_definitions(tras_bench_engine PRIVATE TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tras_bench_engine PRIVATE ${PROJECT_SOURCE_DIR})

# The closed-loop kernel against a straight-line reference loop of the same work (the ratio).
add_executable(tras_bench_kernel bench_kernel.cpp)
target_link_libraries(tras_bench_kernel PRIVATE benchmark::benchmark tras_engine tras_warnings)
target_compile_definitions(tras_bench_kernel PRIVATE TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tras_bench_kernel PRIVATE ${PROJECT_SOURCE_DIR})

# evaluateLanes at each SIMD lane width against evaluate() one by one (speed-up per core).
add_executable(tras_bench_lanes bench_lanes.cpp)
target_link_libraries(tras_bench_lanes PRIVATE benchmark::benchmark tras_engine tras_warnings)
target_compile_definitions(tras_bench_lanes PRIVATE TRAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tras_bench_lanes PRIVATE ${PROJECT_SOURCE_DIR})
