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

void check_mpi(int rc, const std::string& what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(what + ": " + std::string(text, static_cast<std::size_t>(length)));
}

void MpiChannel::send(int rank, int tag, std::string bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("an MPI message of " + std::to_string(bytes.size()) +
                             " bytes, more than MPI can send at once");
  }
  Send& s = in_flight_.emplace_back();
  s.bytes = std::move(bytes);
  bytes_sent_ += s.bytes.size();
  check_mpi(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, rank, tag,
                      MPI_COMM_WORLD, &s.request),
            "sending to MPI rank " + std::to_string(rank));
}

std::optional<IncomingMessage> MpiChannel::receive(int source) {
  int arrived = 0;
  MPI_Status status;
  check_mpi(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status),
            "waiting for MPI messages");
  if (!arrived) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  IncomingMessage m;
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  m.bytes.resize(static_cast<std::size_t>(count));
  check_mpi(
      MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
      "receiving from MPI rank " + std::to_string(m.source));
  bytes_received_ += m.bytes.size();
  return m;
}

bool MpiChannel::poll_sends() {
  bool any = false;
  for (auto it = in_flight_.begin(); it != in_flight_.end();) {
    int done = 0;
    check_mpi(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "sending an MPI message");
    if (done) {
      it = in_flight_.erase(it);
      any = true;
    } else {
      ++it;
    }
  }
  return any;
}

}  // namespace ruda
