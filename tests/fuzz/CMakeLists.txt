# libFuzzer harnesses (clang's -fsanitize=fuzzer): built only with TRAS_BUILD_FUZZERS=ON and
# clang; each compiles the sources it fuzzes directly, with ASan + UBSan. Commands in the .cpp.
set(TRAS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
add_executable(fuzz_mat_v5 fuzz_mat_v5.cpp ${PROJECT_SOURCE_DIR}/src/config/mat_v5.cpp)
target_include_directories(fuzz_mat_v5 PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fuzz_mat_v5 PRIVATE ${TRAS_FUZZ_FLAGS})
target_link_options(fuzz_mat_v5 PRIVATE ${TRAS_FUZZ_FLAGS})
target_link_libraries(fuzz_mat_v5 PRIVATE ZLIB::ZLIB)
