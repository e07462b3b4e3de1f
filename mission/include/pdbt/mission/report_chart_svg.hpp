#pragma once
// Small SVG charts for reports.
#include <string>
#include <vector>

namespace pdbt::mission {

/// A histogram of `values` in `bins` equal-width bins, with the axis labelled in `unit`.
/// Empty input gives an SVG that says so.
std::string render_histogram_svg(const std::vector<double>& values, int bins,
                                 const std::string& unit);

}  // namespace pdbt::mission
