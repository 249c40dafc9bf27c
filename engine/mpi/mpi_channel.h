// The MPI calls the coordinator and its workers share: byte messages sent without blocking
// (each buffer kept alive until MPI is done with it) and received by probing, so that neither
// side ever sits in a blocking MPI call (OpenMPI busy-polls there, taking a core from the
// simulation threads). Built only with MPI.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <list>
#include <optional>
#include <string>

namespace ruda {

struct IncomingMessage {
  int source = 0;
  int tag = 0;
  std::string bytes;
};

class MpiChannel {
 public:
  MpiChannel() = default;
  MpiChannel(const MpiChannel&) = delete;
  MpiChannel& operator=(const MpiChannel&) = delete;

  // starts sending bytes to rank with tag; returns at once
  void send(int rank, int tag, std::string bytes);

  // the next message that has arrived (from `source`, or any rank), if one has
  std::optional<IncomingMessage> receive(int source = MPI_ANY_SOURCE);

  // forgets the sends MPI has finished with; true if any had
  bool poll_sends();
  std::size_t sends_in_flight() const { return in_flight_.size(); }

  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t bytes_received() const { return bytes_received_; }

 private:
  struct Send {
    std::string bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Send> in_flight_;  // a list: buffers must not move while MPI holds them
  std::uint64_t bytes_sent_ = 0, bytes_received_ = 0;
};

// CPU seconds the calling thread has used: communication costs are measured in it, since wall
// time would count the moments a busy machine schedules other threads
double thread_cpu_seconds();

// throws std::runtime_error "what: MPI's message" unless rc is MPI_SUCCESS
void check_mpi(int rc, const std::string& what);

}  // namespace ruda
