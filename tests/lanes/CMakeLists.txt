# SIMD lanes: the model code on lanes vs double (probe_wN.cpp: one unit per width, each with its
# instruction set, like src/lanes' kernels) and evaluateLanes vs evaluate, bit for bit.
tras_add_test(lanes_test_model_lanes test_model_lanes.cpp probe_w2.cpp probe_w4.cpp probe_w8.cpp)
target_link_libraries(lanes_test_model_lanes PRIVATE tras_lanes tras_config)
target_compile_options(lanes_test_model_lanes PRIVATE -ffp-contract=off)
tras_lane_units(lanes_test_model_lanes probe_w4.cpp probe_w8.cpp)  # src/lanes/CMakeLists.txt

tras_add_test(lanes_test_evaluate_lanes test_evaluate_lanes.cpp)
target_link_libraries(lanes_test_evaluate_lanes PRIVATE tras_engine)
