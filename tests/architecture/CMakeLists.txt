# The house kept by a test: #include lines against the arrows of docs/architecture.md.
tras_add_test(architecture_test_includes test_includes.cpp include_rules.cpp)
