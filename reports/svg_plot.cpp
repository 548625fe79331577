#include "reports/svg_plot.h"
#include "reports/html_escape.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace delpsc {
namespace {

constexpr int kWidth = 380, kHeight = 220, kLeft = 50, kRight = 12, kTop = 26, kBottom = 40;
const char* const kColors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"};


std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

void frame(std::ostringstream& s, const std::string& title, const std::string& x_label, const std::string& y_label) {
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<text x=\"" << kWidth / 2 << "\" y=\"16\" text-anchor=\"middle\" font-weight=\"bold\">" << html_escape(title)
    << "</text>\n"
    << "<line x1=\"" << kLeft << "\" y1=\"" << kHeight - kBottom << "\" x2=\"" << kWidth - kRight << "\" y2=\""
    << kHeight - kBottom << "\" stroke=\"black\"/>\n"
    << "<line x1=\"" << kLeft << "\" y1=\"" << kTop << "\" x2=\"" << kLeft << "\" y2=\"" << kHeight - kBottom
    << "\" stroke=\"black\"/>\n"
    << "<text x=\"" << (kLeft + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 6 << "\" text-anchor=\"middle\">"
    << html_escape(x_label) << "</text>\n";
  if (!y_label.empty())
    s << "<text x=\"12\" y=\"" << (kTop + kHeight - kBottom) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 12 "
      << (kTop + kHeight - kBottom) / 2 << ")\">" << html_escape(y_label) << "</text>\n";
}

}  // namespace

std::string svg_histogram(const std::string& title, const std::string& x_label, double from, double to,
                          const std::vector<long>& counts) {
  std::ostringstream s;
  frame(s, title, x_label, "count");
  const long top = counts.empty() ? 1 : std::max<long>(1, *std::max_element(counts.begin(), counts.end()));
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  const double bar_w = counts.empty() ? 0 : plot_w / counts.size();
  for (size_t i = 0; i < counts.size(); ++i) {
    const double h = plot_h * counts[i] / top;
    s << "<rect x=\"" << fmt(kLeft + i * bar_w + 0.5) << "\" y=\"" << fmt(kHeight - kBottom - h) << "\" width=\""
      << fmt(std::max(0.5, bar_w - 1)) << "\" height=\"" << fmt(h) << "\" fill=\"#6a8fc7\"><title>" << counts[i]
      << "</title></rect>\n";
  }
  s << "<text x=\"" << kLeft << "\" y=\"" << kHeight - kBottom + 14 << "\" text-anchor=\"middle\">" << fmt(from)
    << "</text>\n<text x=\"" << kWidth - kRight << "\" y=\"" << kHeight - kBottom + 14 << "\" text-anchor=\"middle\">"
    << fmt(to) << "</text>\n<text x=\"" << kLeft - 4 << "\" y=\"" << kTop + 4 << "\" text-anchor=\"end\">" << top
    << "</text>\n</svg>\n";
  return s.str();
}

std::string svg_lines(const std::string& title, const std::string& x_label, const std::string& y_label,
                      const std::vector<Series>& series, bool log_x, bool log_y) {
  // Axis values: log10 on a log axis, where non-positive values are left out.
  auto usable = [&](double x, double y) { return std::isfinite(x) && std::isfinite(y) && (!log_x || x > 0) && (!log_y || y > 0); };
  auto ax = [&](double x) { return log_x ? std::log10(x) : x; };
  auto ay = [&](double y) { return log_y ? std::log10(y) : y; };
  auto shown_x = [&](double v) { return log_x ? std::pow(10, v) : v; };
  auto shown_y = [&](double v) { return log_y ? std::pow(10, v) : v; };
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Series& ser : series)
    for (size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i)
      if (usable(ser.x[i], ser.y[i])) {
        x0 = std::min(x0, ax(ser.x[i]));
        x1 = std::max(x1, ax(ser.x[i]));
        y0 = std::min(y0, ay(ser.y[i]));
        y1 = std::max(y1, ay(ser.y[i]));
      }
  std::ostringstream s;
  frame(s, title, x_label + (log_x ? " (log)" : ""), y_label + (log_y ? " (log)" : ""));
  if (!(x0 <= x1)) {
    s << "<text x=\"" << kWidth / 2 << "\" y=\"" << kHeight / 2 << "\" text-anchor=\"middle\">no data</text>\n</svg>\n";
    return s.str();
  }
  if (!log_y) y0 = std::min(y0, 0.0);  // a linear count or share starts at 0
  if (x1 - x0 < 1e-9) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + plot_w * (ax(x) - x0) / (x1 - x0); };
  auto py = [&](double y) { return kHeight - kBottom - plot_h * (ay(y) - y0) / (y1 - y0); };
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& ser = series[k];
    const char* color = kColors[k % 6];
    std::ostringstream path;
    for (size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) {
      if (!usable(ser.x[i], ser.y[i])) continue;
      path << (path.tellp() == 0 ? "M" : " L") << fmt(px(ser.x[i])) << " " << fmt(py(ser.y[i]));
      s << "<circle cx=\"" << fmt(px(ser.x[i])) << "\" cy=\"" << fmt(py(ser.y[i])) << "\" r=\"" << (log_x ? 3 : 1.5)
        << "\" fill=\"" << color << "\"><title>" << html_escape(ser.name) << ": " << fmt(ser.x[i]) << ", " << fmt(ser.y[i])
        << "</title></circle>\n";
    }
    s << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << color << "\"/>\n"
      << "<text x=\"" << kLeft + 8 << "\" y=\"" << kTop + 12 + 13 * k << "\" fill=\"" << color << "\">"
      << html_escape(ser.name) << "</text>\n";
  }
  s << "<text x=\"" << kLeft << "\" y=\"" << kHeight - kBottom + 14 << "\" text-anchor=\"middle\">" << fmt(shown_x(x0))
    << "</text>\n<text x=\"" << kWidth - kRight << "\" y=\"" << kHeight - kBottom + 14 << "\" text-anchor=\"middle\">"
    << fmt(shown_x(x1)) << "</text>\n<text x=\"" << kLeft - 4 << "\" y=\"" << kTop + 4 << "\" text-anchor=\"end\">"
    << fmt(shown_y(y1)) << "</text>\n<text x=\"" << kLeft - 4 << "\" y=\"" << kHeight - kBottom
    << "\" text-anchor=\"end\">" << fmt(shown_y(y0)) << "</text>\n</svg>\n";
  return s.str();
}

std::string svg_loglog(const std::string& title, const std::string& x_label, const std::string& y_label,
                       const std::vector<Series>& series) {
  return svg_lines(title, x_label, y_label, series, true, true);
}

}  // namespace delpsc
