#include "cmdp/error.hpp"

namespace cmdp {
namespace {
std::string format(const std::string& file, int line, const std::string& what) {
  std::string where = file.empty() ? std::string("input") : file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": error: " + what;
}
}  // namespace

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line), reason_(what) {}

}  // namespace cmdp
