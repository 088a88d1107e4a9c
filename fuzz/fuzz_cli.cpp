// libFuzzer target: arguments (the input split at NUL bytes) -> a resolved command or a usage
// error (CLI11's, or an InputError), never a crash. Nothing is executed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli.hpp"
#include "cmdp/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  cmdp_app::Cli cli;
  try {
    cli.app.parse(reversed);
    cli.resolve();
  } catch (const CLI::Error&) {
  } catch (const cmdp::InputError&) {
  }
  return 0;
}
