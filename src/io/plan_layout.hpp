#pragma once
// What the plan-file reader and writer share (docs/artifact-format.md): the format names, the order
// of the transition arrays, the flat layout of poses and twists, SHA-256 for digests, and the
// atomic write. Internal to cmdp_io.
#include <openssl/evp.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"

namespace cmdp::plan_layout {

constexpr const char* kFormat = "cmdp-plan";
constexpr const char* kChunkFormat = "cmdp-plan-chunk";

// The option targets and the CSR arrays, with their dataset paths, once: written, read and digested
// in this order (Mdp or const Mdp).
template <class M, class Visitor>
void visit_transition_arrays(M& m, Visitor&& v) {
  v("/options/target", m.option_target);
  v("/transitions/state_rows", m.state_rows);
  v("/transitions/row_action", m.row_action);
  v("/transitions/row_outcomes", m.row_outcomes);
  v("/transitions/next", m.next);
  v("/transitions/prob", m.prob);
  v("/transitions/tau", m.tau);
}

// The first `dim` coordinates of each value, one row each (the layout of /states, /actions and
// the digests).
template <class Value>
std::vector<double> flatten(const std::vector<Value>& values, int dim) {
  if (dim < 1 && !values.empty()) throw std::logic_error("flatten: the dimension of the values is not set");
  std::vector<double> out;
  out.reserve(values.size() * static_cast<std::size_t>(std::max(dim, 0)));
  for (const Value& v : values)
    for (int i = 0; i < dim; ++i) out.push_back(v[i]);
  return out;
}

template <class Value>
std::vector<Value> unflatten(const std::vector<double>& flat, std::size_t n, int dim) {
  std::vector<Value> out(n);
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < dim; ++i) out[k][i] = flat[k * static_cast<std::size_t>(dim) + static_cast<std::size_t>(i)];
  return out;
}

class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new()) { EVP_DigestInit_ex(ctx_, EVP_sha256(), nullptr); }
  ~Sha256() { EVP_MD_CTX_free(ctx_); }
  template <class T>
  void add(const std::vector<T>& v) {
    const std::uint64_t n = v.size() * sizeof(T);
    EVP_DigestUpdate(ctx_, &n, sizeof n);  // length first: arrays cannot run into each other
    if (n) EVP_DigestUpdate(ctx_, v.data(), n);
  }
  void add(const std::string& s) { add(std::vector<char>(s.begin(), s.end())); }
  std::string hex() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    EVP_DigestFinal_ex(ctx_, md, &len);
    std::string out;
    char buf[3];
    for (unsigned i = 0; i < len; ++i) {
      std::snprintf(buf, sizeof buf, "%02x", md[i]);
      out += buf;
    }
    return out;
  }

 private:
  EVP_MD_CTX* ctx_;
};

// Writes `path` through body(file) into PATH.tmp, then renames it over `path`: a reader never sees
// half a file. InputError(path, ...) when it cannot.
void write_to_then_rename(const std::string& path, const std::function<void(h5::File&)>& body);

}  // namespace cmdp::plan_layout
