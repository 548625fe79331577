// Small self-contained SVG plots for the HTML reports (no plotting library:
// the pictures must be deterministic and viewable in any browser).
#pragma once

#include <string>
#include <vector>

namespace delpsc {

// Bars over [from, to) split into counts.size() bins.
std::string svg_histogram(const std::string& title, const std::string& x_label, double from, double to,
                          const std::vector<long>& counts);

struct Series {
  std::string name;
  std::vector<double> x, y;  // same length; points joined in the given order
};

// A line plot of several series, each in its own colour with a legend;
// on a log axis non-positive values are left out. A linear y axis starts at 0.
std::string svg_lines(const std::string& title, const std::string& x_label, const std::string& y_label,
                      const std::vector<Series>& series, bool log_x, bool log_y);

// A log-log line plot of several series (e.g. time against vertices), each
// in its own colour with a legend. Non-positive values are left out.
std::string svg_loglog(const std::string& title, const std::string& x_label, const std::string& y_label,
                       const std::vector<Series>& series);

}  // namespace delpsc
