# The header-only helpers of src/util.
tras_add_test(util_test_util test_util.cpp)
target_link_libraries(util_test_util PRIVATE tras_util)
