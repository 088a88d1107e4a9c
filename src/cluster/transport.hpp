#pragma once
// The MPI messages of a distributed job: tags, polling waits that notice a stop request, and the
// sends, receives and broadcasts built on them. Private to cmdp_mpi.
#include <mpi.h>

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace cmdp::cluster {

// Messages. A worker asks for items (states, candidates, rollouts; kAsk: its thread count); rank 0
// answers each ask with a piece (kPiece: begin, end; begin == end when none is left). The worker
// asks for its next piece before it computes the one it holds, so that the answer comes while it
// works, and sends the results of each piece (kResult) without waiting for rank 0 to take them.
// Once every item is in, rank 0 tells each worker the size of the broadcast that follows (kDone). A
// worker that was asked to stop says so (kStopped).
constexpr int kAsk = 1, kPiece = 2, kDone = 3, kStopped = 4, kResult = 5;
constexpr std::size_t kBcastBlock = std::size_t{1} << 30;  // MPI counts are ints

// A stop request (SIGINT, SIGTERM: the launcher's way of ending a job whose rank died) seen while
// waiting for another rank; the caller says what was saved.
struct Stopped {};

void check(int rc, const char* what);

// Polls instead of blocking in MPI (whose waits spin on a core that a worker thread needs): a
// message that comes at once is seen at once, a long wait costs a wake-up every half millisecond.
class Backoff {
 public:
  explicit Backoff(int max_us = 500) : max_us_(max_us) {}
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, max_us_);
  }
  void reset() { us_ = 20; }

 private:
  int us_ = 20, max_us_;
};

// Waits for a nonblocking operation without blocking inside MPI: a peer that died mid-transfer
// would hold a blocking call for ever, and the launcher kills a stuck rank a second after its
// SIGTERM, before it could say what is saved.
void complete(MPI_Request& request);
// Waits for a message with `tag` from `source`.
MPI_Status await(int source, int tag);
std::vector<char> receive(const MPI_Status& status);
void send(const std::vector<char>& bytes, int dest, int tag);
void broadcast(std::vector<char>& bytes);
// Rank 0's bytes to every rank: their size first (kDone, which also ends a worker's wait for
// pieces), then the bytes.
void publish(std::vector<char>& bytes, int ranks);
std::vector<char> published();

}  // namespace cmdp::cluster
