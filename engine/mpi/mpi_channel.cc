#include "engine/mpi/mpi_channel.h"

#include <time.h>

#include <climits>
#include <stdexcept>

namespace ruda {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void check_mpi(int rc, const char* what, int rank) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(std::string(what) + (rank >= 0 ? " " + std::to_string(rank) : "") +
                           ": " + std::string(text, static_cast<std::size_t>(length)));
}

void MpiChannel::send(int rank, int tag, std::string bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("an MPI message of " + std::to_string(bytes.size()) +
                             " bytes, more than MPI can send at once");
  }
  auto& buffer = buffers_.emplace_back(std::make_unique<std::string>(std::move(bytes)));
  MPI_Request& request = requests_.emplace_back(MPI_REQUEST_NULL);
  bytes_sent_ += buffer->size();
  check_mpi(MPI_Isend(buffer->data(), static_cast<int>(buffer->size()), MPI_BYTE, rank, tag,
                      MPI_COMM_WORLD, &request),
            "sending to MPI rank", rank);
}

bool MpiChannel::receive(IncomingMessage& m, int source) {
  int arrived = 0;
  MPI_Status status;
  check_mpi(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status),
            "waiting for MPI messages");
  if (!arrived) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  m.bytes.resize(static_cast<std::size_t>(count));
  check_mpi(
      MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
      "receiving from MPI rank", m.source);
  bytes_received_ += m.bytes.size();
  return true;
}

bool MpiChannel::poll_sends() {
  if (requests_.empty()) return false;
  done_.resize(requests_.size());
  int count = 0;
  check_mpi(MPI_Testsome(static_cast<int>(requests_.size()), requests_.data(), &count, done_.data(),
                         MPI_STATUSES_IGNORE),
            "sending an MPI message");
  if (count <= 0) return false;  // MPI_UNDEFINED: no active request (cannot happen here)
  // MPI set the finished requests to MPI_REQUEST_NULL: their buffers go, the rest close up
  for (int i = 0; i < count; ++i) buffers_[static_cast<std::size_t>(done_[i])].reset();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < requests_.size(); ++i) {
    if (!buffers_[i]) continue;
    requests_[kept] = requests_[i];
    buffers_[kept] = std::move(buffers_[i]);
    ++kept;
  }
  requests_.resize(kept);
  buffers_.resize(kept);
  return true;
}

}  // namespace ruda
