// libFuzzer target: YAML text -> a Scene or an InputError, nothing else (no crash, no other
// exception, no sanitizer report).
#include <cstddef>
#include <cstdint>
#include <string>

#include "cmdp/error.hpp"
#include "cmdp/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cmdp::Scene scene = cmdp::parse_scene(text, "fuzz.yaml");
    (void)scene.body_radius();
  } catch (const cmdp::InputError&) {
  }
  return 0;
}
