// The MPI calls the coordinator and its workers share: byte messages sent without blocking
// (each buffer kept alive until MPI is done with it) and received by probing, so that neither
// side ever sits in a blocking MPI call (OpenMPI busy-polls there, taking a core from the
// simulation threads). Built only with MPI.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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

  // the next message that has arrived (from `source`, or any rank), into m, whose buffer is
  // reused (no allocation per message once it has grown); false if none has
  bool receive(IncomingMessage& m, int source = MPI_ANY_SOURCE);

  // forgets the sends MPI has finished with (one MPI call for all); true if any had
  bool poll_sends();
  std::size_t sends_in_flight() const { return requests_.size(); }

  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t bytes_received() const { return bytes_received_; }

 private:
  // side by side, so that MPI_Testsome sees the requests as one array; the buffers are on the
  // heap, since MPI reads them until their send is done
  std::vector<MPI_Request> requests_;
  std::vector<std::unique_ptr<std::string>> buffers_;
  std::vector<int> done_;  // MPI_Testsome's indices, kept for its capacity
  std::uint64_t bytes_sent_ = 0, bytes_received_ = 0;
};

// CPU seconds the calling thread has used: communication costs are measured in it, since wall
// time would count the moments a busy machine schedules other threads
double thread_cpu_seconds();

// throws std::runtime_error "what: MPI's message" ("what RANK: ..." when rank >= 0) unless rc
// is MPI_SUCCESS; the text is built only then, since this runs for every MPI call
void check_mpi(int rc, const char* what, int rank = -1);

}  // namespace ruda
