# distributed evaluation over MPI (mpi_session.h): rank 0 coordinates, the other ranks evaluate.
# without MPI (RUDA_MPI=OFF, or AUTO and none found) mpi_stub.cc stands in: every process is a
# local one, and a job of several ranks or bench --mpi is refused. MPI's C interface, from C++
# (the deprecated C++ bindings are left out)
if(NOT RUDA_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
ruda_optional_part(MPI "${MPI_CXX_FOUND}" "libopenmpi-dev (or another MPI)")

# what any build has: the session's state, the wire format, the choice of evaluator
add_library(ruda_mpi STATIC make_evaluator.cc mpi_messages.cc mpi_session.cc)
target_link_libraries(ruda_mpi PUBLIC ruda_engine)
if(RUDA_MPI_BUILT)
  target_sources(ruda_mpi PRIVATE mpi_launch.cc mpi_channel.cc mpi_evaluator.cc mpi_worker.cc)
  target_link_libraries(ruda_mpi PUBLIC MPI::MPI_CXX)
else()
  target_sources(ruda_mpi PRIVATE mpi_stub.cc)
endif()
