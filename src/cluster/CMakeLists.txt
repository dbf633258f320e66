# MPI campaigns: the batch dispatcher over ranks and the worker loop (MPI only here), and the
# bytes the ranks exchange (no MPI).
add_library(tras_cluster STATIC session.cpp wire.cpp)
target_include_directories(tras_cluster PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tras_cluster PUBLIC tras_engine PRIVATE tras_warnings)
if(TRAS_WITH_MPI)
  target_link_libraries(tras_cluster PRIVATE MPI::MPI_C)
  # The C API only (mpi.h would otherwise pull in the deprecated C++ bindings).
  target_compile_definitions(tras_cluster PRIVATE TRAS_WITH_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
