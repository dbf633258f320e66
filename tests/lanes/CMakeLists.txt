# SIMD lanes: the model code on lanes vs double (probe_wN.cpp: one unit per width, each with its
# instruction set, like src/lanes' kernels) and evaluateLanes vs evaluate, bit for bit.
tras_add_test(lanes_test_model_lanes test_model_lanes.cpp probe_w2.cpp probe_w4.cpp probe_w8.cpp)
target_link_libraries(lanes_test_model_lanes PRIVATE tras_lanes tras_config)
target_compile_options(lanes_test_model_lanes PRIVATE -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_compile_definitions(lanes_test_model_lanes PRIVATE TRAS_LANES_X86=1)
  set(_eigen_as_baseline "EIGEN_DONT_VECTORIZE;EIGEN_MAX_STATIC_ALIGN_BYTES=16")
  set_source_files_properties(probe_w4.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-Wno-maybe-uninitialized"
                              COMPILE_DEFINITIONS "${_eigen_as_baseline}")
  set_source_files_properties(probe_w8.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-Wno-maybe-uninitialized"
                              COMPILE_DEFINITIONS "${_eigen_as_baseline}")
endif()

tras_add_test(lanes_test_evaluate_lanes test_evaluate_lanes.cpp)
target_link_libraries(lanes_test_evaluate_lanes PRIVATE tras_engine)
