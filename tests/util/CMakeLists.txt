# The header-only helpers of src/util.
tras_add_test(util_test_util test_util.cpp)
target_link_libraries(util_test_util PRIVATE tras_util)
tras_add_test(util_test_atomic_file test_atomic_file.cpp)
target_link_libraries(util_test_atomic_file PRIVATE tras_util)
