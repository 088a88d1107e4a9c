#include "cluster/transport.hpp"

#include <algorithm>

#include "cluster/row_codec.hpp"
#include "cmdp/interrupt.hpp"

namespace cmdp::cluster {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

void complete(MPI_Request& request) {
  Backoff backoff(50);  // tight: collectives progress only while tested
  for (;;) {
    int done = 0;
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    if (stop_requested().load()) throw Stopped{};
    backoff.wait();
  }
}

MPI_Status await(int source, int tag) {
  Backoff backoff;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (flag) return status;
    if (stop_requested().load()) throw Stopped{};
    backoff.wait();
  }
}

std::vector<char> receive(const MPI_Status& status) {
  int n = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &n), "MPI_Get_count");
  std::vector<char> bytes(static_cast<std::size_t>(n));
  MPI_Request request;
  check(MPI_Irecv(bytes.data(), n, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, &request), "MPI_Irecv");
  complete(request);
  return bytes;
}

void send(const std::vector<char>& bytes, int dest, int tag) {
  MPI_Request request;
  check(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &request),
        "MPI_Isend");
  complete(request);
}

void broadcast(std::vector<char>& bytes) {
  for (std::size_t off = 0; off < bytes.size(); off += kBcastBlock) {
    MPI_Request request;
    check(MPI_Ibcast(bytes.data() + off, static_cast<int>(std::min(kBcastBlock, bytes.size() - off)), MPI_BYTE, 0,
                     MPI_COMM_WORLD, &request),
          "MPI_Ibcast");
    complete(request);
  }
}

void publish(std::vector<char>& bytes, int ranks) {
  cluster::ByteWriter size;
  size.put<std::uint64_t>(bytes.size());
  for (int w = 1; w < ranks; ++w) send(size.bytes, w, kDone);
  broadcast(bytes);
}

std::vector<char> published() {
  const std::vector<char> size_bytes = receive(await(0, kDone));
  cluster::ByteReader size(size_bytes.data(), size_bytes.size());
  std::vector<char> all(static_cast<std::size_t>(size.get<std::uint64_t>()));
  broadcast(all);
  return all;
}

}  // namespace cmdp::cluster
