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
# pagmo's headers stay in pagmo_replay.cpp (PRIVATE: nothing else sees them).
target_link_libraries(tras_tuners PRIVATE NLopt::nlopt Pagmo::pagmo tras_warnings)
