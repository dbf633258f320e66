# Installs the build into a temporary prefix and builds a C and a C++ program against it with
# pkg-config (tests/install/install_test.sh).
add_test(NAME install.IntoTemporaryPrefixAndBuildAgainstIt
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install.IntoTemporaryPrefixAndBuildAgainstIt PROPERTIES TIMEOUT 300)
