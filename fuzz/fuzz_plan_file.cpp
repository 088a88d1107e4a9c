// libFuzzer target: bytes -> a plan file read back, or an InputError naming the file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cmdp/artifact.hpp"
#include "cmdp/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/cmdp-fuzz-plan-" + std::to_string(getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const cmdp::PlanArtifact a = cmdp::read_plan_file(path);
    (void)a.digest;
  } catch (const cmdp::InputError&) {
  }
  return 0;
}
