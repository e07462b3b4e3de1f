#include "pdbt/mission/report_chart_svg.hpp"

#include <algorithm>

#include "pdbt/mission/html.hpp"

namespace pdbt::mission {

namespace {
constexpr int kWidth = 520, kHeight = 200, kLeft = 40, kBottom = 30, kTop = 10;
}

std::string render_histogram_svg(const std::vector<double>& values, int bins,
                                 const std::string& unit) {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" +
                    std::to_string(kWidth) + "\" height=\"" + std::to_string(kHeight) +
                    "\" role=\"img\" aria-label=\"histogram\">";
  if (values.empty() || bins <= 0) {
    return out + "<text x=\"10\" y=\"20\">no runs</text></svg>";
  }
  auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  double lo = *lo_it, hi = *hi_it;
  if (hi - lo < 1e-9) hi = lo + 1.0;  // one value: a single bar in a bin of width 1
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    int b = static_cast<int>((v - lo) / (hi - lo) * bins);
    counts[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))]++;
  }
  int peak = *std::max_element(counts.begin(), counts.end());
  const double plot_w = kWidth - kLeft - 10, plot_h = kHeight - kBottom - kTop;
  const double bar_w = plot_w / bins;
  for (int b = 0; b < bins; ++b) {
    double h = plot_h * counts[static_cast<std::size_t>(b)] / std::max(1, peak);
    double x = kLeft + b * bar_w, y = kTop + plot_h - h;
    out += "<rect class=\"bar\" x=\"" + html::number(x + 1) + "\" y=\"" + html::number(y) +
           "\" width=\"" + html::number(bar_w - 2) + "\" height=\"" + html::number(h) +
           "\"><title>" + std::to_string(counts[static_cast<std::size_t>(b)]) + " runs in [" +
           html::number(lo + b * (hi - lo) / bins) + ", " +
           html::number(lo + (b + 1) * (hi - lo) / bins) + ") " + html::escape(unit) +
           "</title></rect>";
  }
  out += "<line class=\"axis\" x1=\"" + std::to_string(kLeft) + "\" y1=\"" +
         html::number(kTop + plot_h) + "\" x2=\"" + std::to_string(kWidth - 10) + "\" y2=\"" +
         html::number(kTop + plot_h) + "\"/>";
  out += "<text x=\"" + std::to_string(kLeft) + "\" y=\"" + std::to_string(kHeight - 8) + "\">" +
         html::number(lo) + " " + html::escape(unit) + "</text>";
  out += "<text x=\"" + std::to_string(kWidth - 10) + "\" y=\"" + std::to_string(kHeight - 8) +
         "\" text-anchor=\"end\">" + html::number(hi) + " " + html::escape(unit) + "</text>";
  out +=
      "<text x=\"4\" y=\"" + std::to_string(kTop + 12) + "\">" + std::to_string(peak) + "</text>";
  return out + "</svg>";
}

}  // namespace pdbt::mission
