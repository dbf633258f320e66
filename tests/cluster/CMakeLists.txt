# MPI campaigns: the wire format and batch slices (no MPI), and `mpirun -n R tras tune` on
# loopback (skipped in a build without MPI).
tras_add_test(cluster_test_wire test_wire.cpp)
target_link_libraries(cluster_test_wire PRIVATE tras_cluster)
tras_add_test(cluster_test_mpi_campaign test_mpi_campaign.cpp)
target_link_libraries(cluster_test_mpi_campaign PRIVATE tras_util)
add_dependencies(cluster_test_mpi_campaign tras)
target_compile_definitions(cluster_test_mpi_campaign PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
if(TRAS_WITH_MPI)
  target_compile_definitions(cluster_test_mpi_campaign PRIVATE TRAS_WITH_MPI=1
                             TRAS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
