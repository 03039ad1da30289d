// Tests of line plots: layout (pure) and a rendered plot with text.
#include "render/plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/palette.h"
#include "render/renderer.h"

namespace pitch::render {
namespace {

LinePlot learning_curves(AxisScale y_scale) {
  LinePlot plot;
  plot.title = "Learning curves";
  plot.x.title = "episode";
  plot.y.title = "steps";
  plot.y.scale = y_scale;
  for (int k = 0; k < 2; ++k) {
    Series s;
    s.label = k == 0 ? "SARSA" : "Q-learning";
    for (int i = 1; i <= 50; ++i) {
      const double y = 2000.0 * std::exp(-i / (8.0 + 6.0 * k)) + 40.0;
      s.x.push_back(i);
      s.y.push_back(y);
      s.lower.push_back(0.8 * y);
      s.upper.push_back(1.2 * y);
    }
    plot.series.push_back(s);
  }
  return plot;
}

std::vector<std::string> texts_of(const Scene& scene) {
  std::vector<std::string> out;
  for (const Primitive& p : scene.overlay.items) {
    if (const Text* t = std::get_if<Text>(&p)) out.push_back(t->text);
  }
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(PlotLayoutTest, TitlesTicksLegendAndBands) {
  const Scene scene = plot_scene(learning_curves(AxisScale::kLinear), 800, 500);
  EXPECT_EQ(scene.view.width_px, 800);
  EXPECT_EQ(scene.view.height_px, 500);
  const std::vector<std::string> texts = texts_of(scene);
  for (const char* s : {"Learning curves", "episode", "steps", "SARSA", "Q-learning", "10", "20",
                        "30", "40", "50", "0", "500", "1000", "1500", "2000"}) {
    EXPECT_TRUE(contains(texts, s)) << s;
  }
  EXPECT_EQ(count_of<Triangles>(scene.overlay), 2);  // one band per series
  // The y-axis title is the one vertical text.
  int vertical = 0;
  for (const Primitive& p : scene.overlay.items) {
    if (const Text* t = std::get_if<Text>(&p)) vertical += t->vertical ? 1 : 0;
  }
  EXPECT_EQ(vertical, 1);
}

TEST(PlotLayoutTest, LogAxisLabelsDecades) {
  const std::vector<std::string> texts = texts_of(plot_scene(learning_curves(AxisScale::kLog)));
  EXPECT_TRUE(contains(texts, "100"));
  EXPECT_TRUE(contains(texts, "1000"));
  EXPECT_FALSE(contains(texts, "1500"));
}

TEST(PlotLayoutTest, NonFiniteAndNonPositivePointsBreakTheLine) {
  LinePlot plot;
  Series s;
  s.x = {1, 2, 3, 4, 5, 6};
  s.y = {1, 2, NAN, 4, 5, 6};
  plot.series.push_back(s);
  int runs = 0;
  for (const Primitive& p : plot_scene(plot).overlay.items) {
    if (const Polyline* l = std::get_if<Polyline>(&p)) runs += l->color == palette(0) ? 1 : 0;
  }
  EXPECT_EQ(runs, 2);
  plot.y.scale = AxisScale::kLog;
  plot.series[0].y = {1, 2, 3, -4, 5, 6};
  EXPECT_NO_THROW(plot_scene(plot));
}

TEST(PlotLayoutTest, MismatchedSeriesAreRejected) {
  LinePlot plot;
  Series s;
  s.label = "broken";
  s.x = {1, 2, 3};
  s.y = {1, 2};
  plot.series.push_back(s);
  try {
    plot_scene(plot);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("broken"), std::string::npos);
  }
  plot.series[0].y = {1, 2, 3};
  plot.series[0].lower = {0, 1};
  plot.series[0].upper = {2, 3};
  EXPECT_THROW(plot_scene(plot), std::invalid_argument);
}

TEST(PlotRenderTest, RendersNonBlankWithTextPixels) {
  Renderer renderer;
  const LinePlot plot = learning_curves(AxisScale::kLinear);
  const Image image = renderer.render(plot_scene(plot, 800, 500));
  LinePlot untitled = plot;
  untitled.title.clear();
  const Image without_title = renderer.render(plot_scene(untitled, 800, 500));
  auto dark = [](const Image& im, int x0, int y0, int x1, int y1) {
    long n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) n += im.at(x, y)[0] < 90 && im.at(x, y)[1] < 90 ? 1 : 0;
    }
    return n;
  };
  // Title text at the top centre, present only when there is a title.
  EXPECT_GT(dark(image, 300, 0, 500, 30), 50);
  EXPECT_EQ(dark(without_title, 300, 0, 500, 9), 0);
  // Tick labels below the plot area and left of it.
  EXPECT_GT(dark(image, 60, 440, 800, 480), 50);
  EXPECT_GT(dark(image, 0, 40, 60, 440), 50);
  // The first series' colour is on the image.
  const Color c = palette(0);
  long series_pixels = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    series_pixels += std::abs(image.rgba[i] - std::lround(c.r * 255)) < 12 &&
                     std::abs(image.rgba[i + 1] - std::lround(c.g * 255)) < 12 &&
                     std::abs(image.rgba[i + 2] - std::lround(c.b * 255)) < 12;
  }
  EXPECT_GT(series_pixels, 300);
}

}  // namespace
}  // namespace pitch::render
