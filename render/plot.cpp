// pitch::render line plots. Data are mapped to pixels here; lines that leave the plot area are
// hidden by redrawing the margins over them, then axes and labels go on top.
#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/palette.h"
#include "render/text.h"
#include "render/ticks.h"

namespace pitch::render {
namespace {

constexpr Color kInk = rgb(0x222222);
constexpr Color kGridColor = rgb(0xe3e3e3);
constexpr Color kFrame = rgb(0x555555);
constexpr double kTickText = 12.0, kTitleText = 16.0, kAxisText = 13.0, kTickLen = 5.0;

struct AxisMap {
  bool log = false;
  double lo = 0.0, hi = 1.0;  // in transformed units (log10 for log axes)
  double p0 = 0.0, p1 = 1.0;  // pixels of lo and hi
  double transform(double v) const { return log ? (v > 0.0 ? std::log10(v) : NAN) : v; }
  double to_px(double v) const { return p0 + (transform(v) - lo) / (hi - lo) * (p1 - p0); }
};

// The data range of one axis in transformed units, padded, or the fixed limits.
void axis_limits(const Axis& axis, const std::vector<double>& values, bool pad, AxisMap& map) {
  map.log = axis.scale == AxisScale::kLog;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    const double t = map.transform(v);
    if (std::isfinite(t)) lo = std::min(lo, t), hi = std::max(hi, t);
  }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi == lo) {
    const double d = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= map.log ? 0.5 : d, hi += map.log ? 0.5 : d;
  } else if (pad) {
    const double d = 0.05 * (hi - lo);
    lo -= d, hi += d;
  }
  if (!std::isnan(axis.min) && std::isfinite(map.transform(axis.min))) lo = map.transform(axis.min);
  if (!std::isnan(axis.max) && std::isfinite(map.transform(axis.max))) hi = map.transform(axis.max);
  if (!(hi > lo)) hi = lo + 1.0;
  map.lo = lo, map.hi = hi;
}

std::vector<double> axis_ticks(const AxisMap& m, int target) {
  if (m.log) return log_ticks(std::pow(10.0, m.lo), std::pow(10.0, m.hi));
  return nice_ticks(m.lo, m.hi, target);
}

std::vector<std::string> tick_labels(const std::vector<double>& ticks, const AxisMap& m) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::abs(ticks[i]);
    if (m.log) step = ticks[i];  // decades: label each by its own magnitude
    if (step == 0.0) step = 1.0;
    out.push_back(format_tick(ticks[i], step));
  }
  return out;
}

void check_series(const Series& s, std::size_t index) {
  const std::string name =
      "series " + std::to_string(index) + (s.label.empty() ? "" : " '" + s.label + "'");
  if (s.x.size() != s.y.size()) {
    throw std::invalid_argument(name + ": x has " + std::to_string(s.x.size()) + " values, y " +
                                std::to_string(s.y.size()));
  }
  if ((!s.lower.empty() || !s.upper.empty()) &&
      (s.lower.size() != s.x.size() || s.upper.size() != s.x.size())) {
    throw std::invalid_argument(name + ": lower and upper need one value per x");
  }
}

/// The plot's frame in pixels and the axis maps, from the text that goes into the margins.
struct Layout {
  AxisMap mx, my;
  Vec2 lo, hi;  // the plot area's top-left and bottom-right corners
  std::vector<double> xticks, yticks;
};

/// Phase: the data limits of both axes.
void fit_axes(const LinePlot& plot, Layout& l) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    check_series(s, i);
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    ys.insert(ys.end(), s.lower.begin(), s.lower.end());
    ys.insert(ys.end(), s.upper.begin(), s.upper.end());
  }
  axis_limits(plot.x, xs, false, l.mx);
  axis_limits(plot.y, ys, true, l.my);
}

/// Phase: the margins from the title, tick labels and axis titles; the ticks of both axes.
void lay_out(const LinePlot& plot, int width_px, int height_px, Layout& l) {
  const double top = 12.0 + (plot.title.empty() ? 0.0 : text_height(kTitleText) + 6.0);
  const double bottom = 8.0 + kTickLen + text_height(kTickText) + 4.0 +
                        (plot.x.title.empty() ? 0.0 : text_height(kAxisText) + 4.0);
  const double plot_h_guess = height_px - top - bottom;
  const std::vector<double> yticks_guess =
      axis_ticks(l.my, std::clamp(int(plot_h_guess / 60), 3, 10));
  double ylabel_w = 0.0;
  for (const std::string& label : tick_labels(yticks_guess, l.my))
    ylabel_w = std::max(ylabel_w, text_width(label, kTickText));
  const double left = 10.0 + (plot.y.title.empty() ? 0.0 : text_height(kAxisText) + 6.0) +
                      ylabel_w + kTickLen + 5.0;
  const double right = 20.0;
  l.lo = {std::round(left), std::round(top)};
  l.hi = {std::round(width_px - right), std::round(height_px - bottom)};
  l.mx.p0 = l.lo.x, l.mx.p1 = l.hi.x;
  l.my.p0 = l.hi.y, l.my.p1 = l.lo.y;  // y grows upward
  l.xticks = axis_ticks(l.mx, std::clamp(int((l.hi.x - l.lo.x) / 90), 3, 10));
  l.yticks = axis_ticks(l.my, std::clamp(int((l.hi.y - l.lo.y) / 60), 3, 10));
}

/// Phase: the grid lines under the data.
void draw_grid(const Layout& l, Layer& ov) {
  for (double t : l.xticks)
    ov.add(Polyline{{{l.mx.to_px(t), l.lo.y}, {l.mx.to_px(t), l.hi.y}}, kGridColor, 1.0, false});
  for (double t : l.yticks)
    ov.add(Polyline{{{l.lo.x, l.my.to_px(t)}, {l.hi.x, l.my.to_px(t)}}, kGridColor, 1.0, false});
}

/// Phase: one series' band (a quad per interval where both ends are drawable) and its line,
/// broken at points that cannot be drawn.
void draw_series(const Series& s, Color color, const Layout& l, Layer& ov) {
  const AxisMap &mx = l.mx, &my = l.my;
  if (!s.lower.empty()) {
    Triangles band{{}, with_alpha(color, 0.2f)};
    for (std::size_t k = 0; k + 1 < s.x.size(); ++k) {
      const Vec2 a{mx.to_px(s.x[k]), my.to_px(s.lower[k])},
          b{mx.to_px(s.x[k]), my.to_px(s.upper[k])};
      const Vec2 c{mx.to_px(s.x[k + 1]), my.to_px(s.upper[k + 1])},
          d{mx.to_px(s.x[k + 1]), my.to_px(s.lower[k + 1])};
      if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.y) && std::isfinite(c.x) &&
            std::isfinite(c.y) && std::isfinite(d.y))) {
        continue;
      }
      band.vertices.insert(band.vertices.end(), {a, b, c, a, c, d});
    }
    ov.add(std::move(band));
  }
  std::vector<Vec2> run;
  auto flush = [&] {
    if (run.size() >= 2) ov.add(Polyline{run, color, s.width_px, false});
    if (run.size() == 1 && !s.markers)
      ov.add(Marker{run[0], MarkerShape::kDisc, color, 2.0 * s.width_px + 2.0});
    run.clear();
  };
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const Vec2 p{mx.to_px(s.x[k]), my.to_px(s.y[k])};
    if (std::isfinite(p.x) && std::isfinite(p.y)) {
      run.push_back(p);
      if (s.markers) ov.add(Marker{p, MarkerShape::kDisc, color, 2.5 * s.width_px + 2.0});
    } else {
      flush();
    }
  }
  flush();
}

/// Phase: hide whatever left the plot area, then the frame, the ticks and their labels.
void draw_frame(const Layout& l, int width_px, int height_px, Color paper, Layer& ov) {
  const Vec2 lo = l.lo, hi = l.hi;
  ov.add(FilledRect{{0.0, 0.0}, {double(width_px), lo.y}, paper});
  ov.add(FilledRect{{0.0, hi.y}, {double(width_px), double(height_px)}, paper});
  ov.add(FilledRect{{0.0, lo.y}, {lo.x, hi.y}, paper});
  ov.add(FilledRect{{hi.x, lo.y}, {double(width_px), hi.y}, paper});
  // Four straight sides rather than one closed line: axis-aligned segments are drawn crisp.
  ov.add(Polyline{{lo, {hi.x, lo.y}}, kFrame, 1.0, false});
  ov.add(Polyline{{{hi.x, lo.y}, hi}, kFrame, 1.0, false});
  ov.add(Polyline{{hi, {lo.x, hi.y}}, kFrame, 1.0, false});
  ov.add(Polyline{{{lo.x, hi.y}, lo}, kFrame, 1.0, false});
  const std::vector<std::string> xlabels = tick_labels(l.xticks, l.mx);
  for (std::size_t i = 0; i < l.xticks.size(); ++i) {
    const double x = l.mx.to_px(l.xticks[i]);
    ov.add(Polyline{{{x, hi.y}, {x, hi.y + kTickLen}}, kFrame, 1.0, false});
    ov.add(Text{{x, hi.y + kTickLen + 2.0}, xlabels[i], kTickText, kInk, Anchor::kTop, false});
  }
  const std::vector<std::string> ylabels = tick_labels(l.yticks, l.my);
  for (std::size_t i = 0; i < l.yticks.size(); ++i) {
    const double y = l.my.to_px(l.yticks[i]);
    ov.add(Polyline{{{lo.x - kTickLen, y}, {lo.x, y}}, kFrame, 1.0, false});
    ov.add(Text{{lo.x - kTickLen - 3.0, y}, ylabels[i], kTickText, kInk, Anchor::kRight, false});
  }
}

/// Phase: the axis titles and the plot's title.
void draw_titles(const LinePlot& plot, const Layout& l, int height_px, Layer& ov) {
  const Vec2 lo = l.lo, hi = l.hi;
  if (!plot.x.title.empty()) {
    ov.add(Text{{0.5 * (lo.x + hi.x), double(height_px) - 6.0},
                plot.x.title,
                kAxisText,
                kInk,
                Anchor::kBottom,
                false});
  }
  if (!plot.y.title.empty()) {
    ov.add(Text{{8.0, 0.5 * (lo.y + hi.y)}, plot.y.title, kAxisText, kInk, Anchor::kTop, true});
  }
  if (!plot.title.empty()) {
    ov.add(Text{{0.5 * (lo.x + hi.x), 8.0}, plot.title, kTitleText, kInk, Anchor::kTop, false});
  }
}

}  // namespace

Scene plot_scene(const LinePlot& plot, int width_px, int height_px) {
  if (width_px < 64 || height_px < 64) throw std::invalid_argument("plot_scene: image too small");
  Layout l;
  fit_axes(plot, l);
  lay_out(plot, width_px, height_px, l);
  Scene scene;
  scene.view = {{0.0, 0.0}, {double(width_px), double(height_px)}, width_px, height_px};
  scene.background = rgb(0xffffff);
  Layer& ov = scene.overlay;
  if (plot.grid) draw_grid(l, ov);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const Color color = s.color.a > 0.0f ? s.color : palette(static_cast<int>(i));
    draw_series(s, color, l, ov);
    if (!s.label.empty()) legend.push_back({color, s.label, Swatch::kLine});
  }
  draw_frame(l, width_px, height_px, scene.background, ov);
  draw_titles(plot, l, height_px, ov);
  add_legend(ov, legend, l.lo, l.hi, plot.legend, 12.0);
  return scene;
}

}  // namespace pitch::render
