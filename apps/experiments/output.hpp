#pragma once
// How the experiments write what they measured: files, CSV fields, lists on the command line.
#include <string>
#include <vector>

#include "../summary.hpp"

namespace cmdp_app {

// Writes (replaces) a text file; an InputError naming it if that fails.
void write_text(const std::string& path, const std::string& text);
// The reports as one JSON array (to_json of each), into `path`.
void write_reports(const std::string& path, const std::vector<RunReport>& reports);
// A number for a CSV field ("" when not finite).
std::string csv_number(double v);
// The directory for --plots, created if needed.
void make_plot_dir(const std::string& dir);
// "1,2,4" -> positive numbers, or an InputError naming the option.
template <class T>
std::vector<T> parse_list(const std::string& text, const std::string& option);

}  // namespace cmdp_app
