// libFuzzer target: bytes -> the convex pieces of a mesh or an InputError, nothing else (no crash,
// no other exception, no sanitizer report). The first byte picks the format (STL or OBJ).
#include <cstddef>
#include <cstdint>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    cmdp::MeshOptions opt;
    opt.max_piece_vertices = 64;  // small limits: the fuzzer's inputs are small too
    opt.max_pieces = 64;
    (void)cmdp::parse_mesh(bytes, data[0] & 1 ? "fuzz.obj" : "fuzz.stl", opt);
  } catch (const cmdp::InputError&) {
  }
  return 0;
}
