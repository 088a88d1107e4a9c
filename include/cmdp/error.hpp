#pragma once
// Errors in what a user gave cmdp (scene files, command-line values). The CLI prints them and exits 2.
#include <stdexcept>
#include <string>

namespace cmdp {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means the problem is not tied to a line.
  InputError(std::string file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace cmdp
