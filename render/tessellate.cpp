// pitch::render tessellation into pixel-space triangles. Lines are quads with round joins and
// caps (discs), so any width looks the same; anti-aliasing is left to the rasterizer (MSAA).
#include "render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pitch::render {
namespace {

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

Vec2 unit(Vec2 v) {
  const double n = v.norm();
  return n > 0.0 ? (1.0 / n) * v : Vec2{0.0, 0.0};
}

Vec2 perp(Vec2 v) {
  return {-v.y, v.x};
}

int circle_segments(double radius_px) {
  const int n = static_cast<int>(std::ceil(2.0 * std::numbers::pi * radius_px / 2.5));
  return std::clamp(n, 8, 128);
}

class Tessellator {
 public:
  Tessellator(DrawList& out, const View* view) : out_(out), view_(view) {
    if (view_ != nullptr) scale_ = pixels_per_unit(*view_);
  }

  void draw(const Layer& layer) {
    for (const Primitive& p : layer.items) std::visit([this](const auto& item) { add(item); }, p);
  }

 private:
  Vec2 map(Vec2 p) const { return view_ != nullptr ? world_to_pixel(*view_, p) : p; }

  void begin_triangles() {
    if (out_.batches.empty() || out_.batches.back().text != nullptr) {
      DrawBatch batch;
      batch.first_vertex = static_cast<int>(out_.vertices.size());
      out_.batches.push_back(batch);
    }
  }

  void vertex(Vec2 p) {
    out_.vertices.push_back({static_cast<float>(p.x), static_cast<float>(p.y), r_, g_, b_, a_});
  }

  void set_color(Color c) {
    r_ = to_byte(c.r), g_ = to_byte(c.g), b_ = to_byte(c.b), a_ = to_byte(c.a);
  }

  void tri(Vec2 a, Vec2 b, Vec2 c) {
    if (a_ == 0) return;
    begin_triangles();
    vertex(a), vertex(b), vertex(c);
    out_.batches.back().vertex_count += 3;
  }

  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    tri(a, b, c);
    tri(a, c, d);
  }

  void ellipse(Vec2 c, double rx, double ry) {
    if (rx <= 0.0 || ry <= 0.0) return;
    const int n = circle_segments(std::max(rx, ry));
    Vec2 prev{c.x + rx, c.y};
    for (int i = 1; i <= n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      const Vec2 next{c.x + rx * std::cos(t), c.y + ry * std::sin(t)};
      tri(c, prev, next);
      prev = next;
    }
  }

  // An annulus whose centre line has radii (rx, ry), `w` pixels wide.
  void ring(Vec2 c, double rx, double ry, double w) {
    if (w <= 0.0) return;
    const double h = 0.5 * w;
    const int n = circle_segments(std::max(rx, ry) + h);
    for (int i = 0; i < n; ++i) {
      const double t0 = 2.0 * std::numbers::pi * i / n;
      const double t1 = 2.0 * std::numbers::pi * (i + 1) / n;
      auto at = [&](double t, double d) {
        return Vec2{c.x + std::max(0.0, rx + d) * std::cos(t),
                    c.y + std::max(0.0, ry + d) * std::sin(t)};
      };
      quad(at(t0, -h), at(t0, h), at(t1, h), at(t1, -h));
    }
  }

  void segment(Vec2 p, Vec2 q, double w) {
    const Vec2 d = unit(q - p);
    if (d.x == 0.0 && d.y == 0.0) return;
    const Vec2 n = (0.5 * w) * perp(d);
    quad(p + n, q + n, q - n, p - n);
  }

  // Pixel-space polyline with round joins for lines wide enough for them to show.
  void stroke(const std::vector<Vec2>& pts, double w, bool closed) {
    if (pts.size() < 2 || w <= 0.0) return;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) segment(pts[i], pts[i + 1], w);
    if (closed) segment(pts.back(), pts.front(), w);
    if (w > 2.0) {
      for (const Vec2& p : pts) ellipse(p, 0.5 * w, 0.5 * w);
    }
  }

  void add(const FilledRect& r) {
    const Vec2 a = map(r.min), b = map(r.max);
    const Vec2 lo{std::min(a.x, b.x), std::min(a.y, b.y)};
    const Vec2 hi{std::max(a.x, b.x), std::max(a.y, b.y)};
    set_color(r.fill);
    quad(lo, {hi.x, lo.y}, hi, {lo.x, hi.y});
    if (r.outline_px > 0.0) {
      set_color(r.outline);
      stroke({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, r.outline_px, true);
    }
  }

  void add(const Disc& d) {
    const Vec2 c = map(d.centre);
    const double rx = d.radius * scale_.x, ry = d.radius * scale_.y;
    set_color(d.fill);
    ellipse(c, rx, ry);
    if (d.outline_px > 0.0) {
      set_color(d.outline);
      ring(c, rx, ry, d.outline_px);
    }
  }

  void add(const OrientedBox& box) {
    const Vec2 centre = box.pose.position();
    const Vec2 dir{std::cos(box.pose.heading), std::sin(box.pose.heading)};
    const Vec2 along = (0.5 * box.length) * dir;
    const Vec2 across = (0.5 * box.width) * perp(dir);
    const std::vector<Vec2> corners = {map(centre + along + across), map(centre - along + across),
                                       map(centre - along - across), map(centre + along - across)};
    set_color(box.fill);
    quad(corners[0], corners[1], corners[2], corners[3]);
    if (box.outline_px > 0.0) {
      set_color(box.outline);
      stroke(corners, box.outline_px, true);
    }
    if (box.heading_px > 0.0) {
      set_color(box.heading);
      segment(map(centre), map(centre + along), box.heading_px);
    }
  }

  void add(const Polyline& line) {
    std::vector<Vec2> pts;
    pts.reserve(line.points.size());
    for (const Vec2& p : line.points) pts.push_back(map(p));
    set_color(line.color);
    stroke(pts, line.width_px, line.closed);
  }

  void add(const Arrow& arrow) {
    const Vec2 p = map(arrow.from), q = map(arrow.to);
    const double len = (q - p).norm();
    if (len <= 1e-9) return;
    const Vec2 d = (1.0 / len) * (q - p);
    const double head = std::clamp(arrow.head_fraction, 0.0, 1.0) * len;
    const double half = std::max(0.55 * head, 1.5 * arrow.width_px);
    const Vec2 base = q - head * d;
    set_color(arrow.color);
    if (head < len) segment(p, base + (0.1 * head) * d, arrow.width_px);
    tri(q, base + half * perp(d), base - half * perp(d));
  }

  void add(const Triangles& t) {
    set_color(t.color);
    for (std::size_t i = 0; i + 2 < t.vertices.size(); i += 3) {
      tri(map(t.vertices[i]), map(t.vertices[i + 1]), map(t.vertices[i + 2]));
    }
  }

  void marker_shape(MarkerShape shape, Vec2 c, double r) {
    switch (shape) {
      case MarkerShape::kDisc:
        ellipse(c, r, r);
        break;
      case MarkerShape::kSquare:
        quad({c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}, {c.x - r, c.y + r});
        break;
      case MarkerShape::kDiamond:
        quad({c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y});
        break;
      case MarkerShape::kStar: {
        Vec2 pts[10];
        for (int i = 0; i < 10; ++i) {
          const double t = -0.5 * std::numbers::pi + i * std::numbers::pi / 5.0;
          const double rr = (i % 2 == 0) ? r : 0.42 * r;
          pts[i] = {c.x + rr * std::cos(t), c.y + rr * std::sin(t)};
        }
        for (int i = 0; i < 10; ++i) tri(c, pts[i], pts[(i + 1) % 10]);
        break;
      }
      default:
        break;
    }
  }

  void add(const Marker& m) {
    const Vec2 c = map(m.at);
    const double r = 0.5 * m.size_px;
    if (m.shape == MarkerShape::kRing) {
      if (m.outline.a > 0.0f) {
        set_color(m.outline);
        ring(c, r - 0.5 * m.line_px, r - 0.5 * m.line_px, m.line_px + 2.0);
      }
      set_color(m.color);
      ring(c, r - 0.5 * m.line_px, r - 0.5 * m.line_px, m.line_px);
      return;
    }
    if (m.shape == MarkerShape::kCross) {
      const double a = 0.7071 * r;
      if (m.outline.a > 0.0f) {
        set_color(m.outline);
        stroke({{c.x - a, c.y - a}, {c.x + a, c.y + a}}, m.line_px + 2.0, false);
        stroke({{c.x - a, c.y + a}, {c.x + a, c.y - a}}, m.line_px + 2.0, false);
      }
      set_color(m.color);
      stroke({{c.x - a, c.y - a}, {c.x + a, c.y + a}}, m.line_px, false);
      stroke({{c.x - a, c.y + a}, {c.x + a, c.y - a}}, m.line_px, false);
      return;
    }
    if (m.outline.a > 0.0f) {
      set_color(m.outline);
      marker_shape(m.shape, c, r + m.line_px);
    }
    set_color(m.color);
    marker_shape(m.shape, c, r);
  }

  void add(const Text& t) {
    DrawBatch batch;
    batch.first_vertex = static_cast<int>(out_.vertices.size());
    batch.text = &t;
    batch.text_anchor_px = map(t.at);
    out_.batches.push_back(batch);
  }

  DrawList& out_;
  const View* view_;
  Vec2 scale_{1.0, 1.0};
  std::uint8_t r_ = 0, g_ = 0, b_ = 0, a_ = 255;
};

}  // namespace

DrawList tessellate(const Scene& scene) {
  DrawList out;
  Tessellator(out, &scene.view).draw(scene.world);
  Tessellator(out, nullptr).draw(scene.overlay);
  return out;
}

}  // namespace pitch::render
