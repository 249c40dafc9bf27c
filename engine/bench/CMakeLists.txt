# the engine's benchmarks: throughput against bare stepping, the timestep study, MPI scaling
add_library(ruda_bench STATIC convergence.cc mpi_bench.cc servo_accuracy.cc throughput.cc)
target_link_libraries(ruda_bench PUBLIC ruda_engine ruda_mpi)
