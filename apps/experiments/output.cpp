#include "output.hpp"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cmdp/error.hpp"

namespace cmdp_app {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  if (!(f << text)) throw cmdp::InputError(path, 0, "cannot write this file");
}

void write_reports(const std::string& path, const std::vector<RunReport>& reports) {
  json all = json::array();
  for (const RunReport& r : reports) all.push_back(to_json(r));
  write_text(path, all.dump(2) + "\n");
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << v;
  return os.str();
}

void make_plot_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw cmdp::InputError(dir, 0, "cannot create this directory: " + ec.message());
}

template <class T>
std::vector<T> parse_list(const std::string& text, const std::string& option) {
  std::vector<T> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v) || v <= 0) throw std::invalid_argument(item);
      out.push_back(static_cast<T>(v));
    } catch (const std::exception&) {
      throw cmdp::InputError("cmdp", 0, option + " expects positive numbers separated by commas, got '" + text + "'");
    }
  }
  if (out.empty()) throw cmdp::InputError("cmdp", 0, option + " needs at least one value");
  return out;
}

template std::vector<double> parse_list<double>(const std::string&, const std::string&);
template std::vector<std::size_t> parse_list<std::size_t>(const std::string&, const std::string&);

}  // namespace cmdp_app
