# Generic optimisers behind one ask/tell interface (NLopt, pagmo2; no TRAS types).
find_package(Pagmo REQUIRED)
add_library(tras_tuners STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/tuner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pso.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nlopt_tuner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hybrid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sampling.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pareto.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pagmo_replay.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pagmo_tuner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pagmo_multi.cpp)
# Include root = project root: users write #include "tuners/pso.hpp".
target_include_directories(tras_tuners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tras_tuners PRIVATE NLopt::nlopt ${CMAKE_DL_LIBS} tras_warnings)

# pagmo's headers and library stay in the pagmo module (pagmo_module.hpp): loaded with dlopen
# when a pagmo tuner is first made, so libpagmo's static initialisers (~0.1 s) cost nothing to
# a process that uses none. Built next to the tras executable; installed to lib/tras.
add_library(tras_pagmo MODULE ${CMAKE_CURRENT_SOURCE_DIR}/pagmo_module.cpp)
target_include_directories(tras_pagmo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tras_pagmo PRIVATE Pagmo::pagmo tras_warnings)
set_target_properties(tras_pagmo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)
add_dependencies(tras_tuners tras_pagmo)
target_compile_definitions(tras_tuners PRIVATE
  TRAS_PAGMO_MODULE_NAME="$<TARGET_FILE_NAME:tras_pagmo>"
  TRAS_PAGMO_MODULE_BUILD="$<TARGET_FILE:tras_pagmo>")
install(TARGETS tras_pagmo LIBRARY DESTINATION lib/tras)
