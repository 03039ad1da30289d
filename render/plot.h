// pitch::render line plots: series with optional confidence bands, linear or log axes, nice
// ticks, labels, title and legend, laid out as a Scene in pixels.
//
//   LinePlot plot;
//   plot.title = "Ball finding"; plot.x.title = "episode"; plot.y.title = "steps";
//   plot.y.scale = AxisScale::kLog;
//   plot.series.push_back({"SARSA", x, mean, lo95, hi95});
//   const std::vector<std::uint8_t> png = encode_png(renderer.render(plot_scene(plot, 900, 560)));
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "render/scene.h"
#include "render/scene_builders.h"

namespace pitch::render {

/// One line: y over x, with an optional band lower..upper (same length as x, or empty).
struct Series {
  std::string label;  ///< legend text; empty: not in the legend
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> lower;  ///< band, e.g. a 95% confidence interval
  std::vector<double> upper;
  Color color{0, 0, 0, 0};  ///< alpha 0: palette(series index)
  double width_px = 2.0;
  bool markers = false;  ///< a dot at every point
};

/// Linear or logarithmic (base 10) axis.
enum class AxisScale { kLinear, kLog };

/// An axis: title, scale and optional fixed limits.
struct Axis {
  std::string title;
  AxisScale scale = AxisScale::kLinear;
  double min = std::numeric_limits<double>::quiet_NaN();  ///< NaN: from the data
  double max = std::numeric_limits<double>::quiet_NaN();  ///< NaN: from the data
};

/// A plot of several series.
struct LinePlot {
  std::string title;
  Axis x;
  Axis y;
  std::vector<Series> series;
  Corner legend = Corner::kTopRight;
  bool grid = true;
};

/// Lays out the plot as a width_px x height_px scene (all in the pixel overlay). Throws
/// std::invalid_argument when a series' vectors disagree in length. Points that are not
/// finite (or not positive on a log axis) break the line.
Scene plot_scene(const LinePlot& plot, int width_px = 900, int height_px = 560);

}  // namespace pitch::render
