#pragma once
// States' rows as bytes, for messages between the ranks of a distributed build: what a worker sends
// back for a piece of states, and what rank 0 broadcasts at the end. Native byte order (one
// cluster, one architecture); a message that does not decode is an internal error.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "cmdp/mdp/mdp.hpp"

namespace cmdp::cluster {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void put_array(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const char*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<char> bytes;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  void get_array(std::vector<T>& v) {
    const auto n = get<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end_ - p_) / sizeof(T)) throw std::runtime_error("cluster message: array past its end");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  bool done() const { return p_ == end_; }

 private:
  void take(void* out, std::size_t n) {
    if (n > static_cast<std::size_t>(end_ - p_)) throw std::runtime_error("cluster message: shorter than its contents");
    if (n) std::memcpy(out, p_, n);
    p_ += n;
  }
  const char* p_;
  const char* end_;
};

// A state's stored outcome poses (StateRows::raw, most of a composite state's bytes) serve only
// its reassignment after a refinement round, which one rank does (state s: rank s % K), so they
// travel to rank 0 (for the journal) and from it to that rank alone. kWithout reads them as none.
enum class Raw { kWith, kWithout };
void put_rows(ByteWriter& w, const StateRows& rows, Raw raw);
void get_rows(ByteReader& r, StateRows& rows, Raw raw);

}  // namespace cmdp::cluster
