// pitch::render tessellation into pixel-space triangles. Lines are strips with mitred joins and
// round caps (discs). Anti-aliasing is geometric: each shape's opaque core is shrunk by half a
// pixel and ringed by a fringe whose alpha falls from the shape's to zero over one pixel, so opaque
// cores can be drawn without blending (much cheaper on llvmpipe) and only fringes blend.
#include "render/tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pitch::render {
namespace {

constexpr double kFringe = 0.5;  // half the fringe width, pixels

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

bool same_color(const Vertex& a, const Vertex& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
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
    for (const Primitive& p : layer.items) {
      std::visit([this](const auto& item) { add(item); }, p);
      end_primitive();
    }
  }

 private:
  Vec2 map(Vec2 p) const { return view_ != nullptr ? world_to_pixel(*view_, p) : p; }

  // --- output: a primitive's cores first, then its fringes, batched by blending need ---

  void append(const std::vector<Vertex>& vertices) {
    for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) {
      const Vertex &a = vertices[i], &b = vertices[i + 1], &c = vertices[i + 2];
      const bool blend = a.a < 255 || b.a < 255 || c.a < 255;
      const bool smooth = !(same_color(a, b) && same_color(a, c));
      if (out_.batches.empty() || out_.batches.back().text != nullptr ||
          out_.batches.back().blend != blend || out_.batches.back().smooth != smooth) {
        DrawBatch batch;
        batch.first_vertex = static_cast<int>(out_.vertices.size());
        batch.blend = blend;
        batch.smooth = smooth;
        out_.batches.push_back(batch);
      }
      out_.vertices.insert(out_.vertices.end(), vertices.begin() + i, vertices.begin() + i + 3);
      out_.batches.back().vertex_count += 3;
    }
  }

  void end_primitive() {
    append(core_);
    append(fringe_);
    core_.clear();
    fringe_.clear();
  }

  void set_color(Color c) {
    r_ = to_byte(c.r), g_ = to_byte(c.g), b_ = to_byte(c.b), a_ = to_byte(c.a);
  }

  Vertex vertex(Vec2 p, std::uint8_t alpha) const {
    return {static_cast<float>(p.x), static_cast<float>(p.y), r_, g_, b_, alpha};
  }

  void tri(Vec2 a, Vec2 b, Vec2 c) {
    if (a_ == 0) return;
    core_.insert(core_.end(), {vertex(a, a_), vertex(b, a_), vertex(c, a_)});
  }

  void quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    tri(a, b, c);
    tri(a, c, d);
  }

  // A fringe strip from the edge (i0, i1) at full alpha to (o1, o0) at zero alpha.
  void fringe(Vec2 i0, Vec2 i1, Vec2 o1, Vec2 o0, std::uint8_t alpha) {
    if (alpha == 0) return;
    fringe_.insert(fringe_.end(), {vertex(i0, alpha), vertex(i1, alpha), vertex(o1, 0),
                                   vertex(i0, alpha), vertex(o1, 0), vertex(o0, 0)});
  }

  // --- shapes in pixels ---

  void ellipse(Vec2 c, double rx, double ry) {
    if (rx <= 0.0 || ry <= 0.0 || a_ == 0) return;
    const int n = circle_segments(std::max(rx, ry));
    // Very small discs get fainter instead of smaller than a pixel.
    const std::uint8_t alpha =
        static_cast<std::uint8_t>(a_ * std::min(1.0, 2.0 * std::min(rx, ry)));
    const double ix = std::max(0.0, rx - kFringe), iy = std::max(0.0, ry - kFringe);
    auto at = [&](int i, double ex, double ey) {
      const double t = 2.0 * std::numbers::pi * i / n;
      return Vec2{c.x + ex * std::cos(t), c.y + ey * std::sin(t)};
    };
    for (int i = 0; i < n; ++i) {
      if (ix > 0.0 && iy > 0.0 && alpha == a_) tri(c, at(i, ix, iy), at(i + 1, ix, iy));
      fringe(at(i, ix, iy), at(i + 1, ix, iy), at(i + 1, rx + kFringe, ry + kFringe),
             at(i, rx + kFringe, ry + kFringe), alpha);
    }
  }

  // An annulus whose centre line has radii (rx, ry), `w` pixels wide.
  void ring(Vec2 c, double rx, double ry, double w) {
    if (w <= 0.0 || a_ == 0) return;
    const double h = std::max(0.0, 0.5 * w - kFringe);
    const std::uint8_t alpha = static_cast<std::uint8_t>(a_ * std::min(1.0, w));
    const int n = circle_segments(std::max(rx, ry) + 0.5 * w);
    auto at = [&](int i, double d) {
      const double t = 2.0 * std::numbers::pi * i / n;
      return Vec2{c.x + std::max(0.0, rx + d) * std::cos(t),
                  c.y + std::max(0.0, ry + d) * std::sin(t)};
    };
    const double outer = h + 2.0 * kFringe;
    for (int i = 0; i < n; ++i) {
      if (h > 0.0) quad(at(i, -h), at(i, h), at(i + 1, h), at(i + 1, -h));
      fringe(at(i, h), at(i + 1, h), at(i + 1, outer), at(i, outer), alpha);
      fringe(at(i, -h), at(i + 1, -h), at(i + 1, -outer), at(i, -outer), alpha);
    }
  }

  void segment(Vec2 p, Vec2 q, double w) {
    const Vec2 d = unit(q - p);
    if ((d.x == 0.0 && d.y == 0.0) || a_ == 0) return;
    const Vec2 n = perp(d);
    if (d.x == 0.0 || d.y == 0.0) {
      // Axis-aligned: a hard-edged quad of the full width covers whole pixel columns (rows)
      // and stays crisp; a fringe would only blur it and costs llvmpipe long thin triangles.
      const Vec2 h = (0.5 * std::max(w, 1.0)) * n;
      const std::uint8_t keep = a_;
      a_ = static_cast<std::uint8_t>(a_ * std::min(1.0, w));
      quad(p + h, q + h, q - h, p - h);
      a_ = keep;
      return;
    }
    // Lines thinner than a pixel stay one pixel wide and get fainter.
    const std::uint8_t alpha = static_cast<std::uint8_t>(a_ * std::min(1.0, w));
    const double core = std::max(0.0, 0.5 * w - kFringe);
    const double outer = core + 2.0 * kFringe;
    const Vec2 c = core * n, o = outer * n;
    if (core > 0.0) quad(p + c, q + c, q - c, p - c);
    fringe(p + c, q + c, q + o, p + o, alpha);
    fringe(p - c, q - c, q - o, p - o, alpha);
  }

  // Pixel-space polyline: one strip with mitred joins (miters limited to twice the width, so
  // hairpins narrow rather than spike) and round caps on lines wide enough for them to show.
  void stroke(const std::vector<Vec2>& raw, double w, bool closed) {
    if (w <= 0.0 || a_ == 0) return;
    std::vector<Vec2> pts;
    pts.reserve(raw.size());
    for (const Vec2& p : raw) {
      if (pts.empty() || (p - pts.back()).norm() > 1e-6) pts.push_back(p);
    }
    if (closed && pts.size() > 2 && (pts.front() - pts.back()).norm() <= 1e-6) pts.pop_back();
    if (pts.size() < 2) return;
    // A turn sharper than 120 degrees (a curve's steep spike) would narrow the mitred strip to
    // nothing at the vertex, so the segments either side of it would look faint or dotted: the
    // line is split there into strips drawn at full width, joined by a round dot.
    if (!closed)
      for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const Vec2 d0 = unit(pts[i] - pts[i - 1]), d1 = unit(pts[i + 1] - pts[i]);
        if (d0.dot(d1) >= -0.5) continue;
        stroke({pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(i) + 1}, w, false);
        stroke({pts.begin() + static_cast<std::ptrdiff_t>(i), pts.end()}, w, false);
        if (w <= 2.0) ellipse(pts[i], 0.5 * w, 0.5 * w);  // wider lines get caps anyway
        return;
      }
    if (pts.size() == 2 && !closed) {
      segment(pts[0], pts[1], w);
    } else {
      const std::size_t n = pts.size();
      const std::size_t segments = closed ? n : n - 1;
      std::vector<Vec2> normal(segments);
      for (std::size_t i = 0; i < segments; ++i) normal[i] = perp(unit(pts[(i + 1) % n] - pts[i]));
      std::vector<Vec2> miter(n);
      for (std::size_t i = 0; i < n; ++i) {
        const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
        const Vec2 n0 = has_prev ? normal[(i + segments - 1) % segments] : normal[i];
        const Vec2 n1 = has_next ? normal[i % segments] : n0;
        const Vec2 sum = n0 + n1;
        miter[i] = sum.norm() < 1e-6 ? n1 : (1.0 / std::max(1.0 + n0.dot(n1), 0.5)) * sum;
      }
      const std::uint8_t alpha = static_cast<std::uint8_t>(a_ * std::min(1.0, w));
      const double core = std::max(0.0, 0.5 * w - kFringe);
      const double outer = core + 2.0 * kFringe;
      for (std::size_t i = 0; i < segments; ++i) {
        const std::size_t j = (i + 1) % n;
        const Vec2 p = pts[i], q = pts[j];
        const Vec2 cp = core * miter[i], cq = core * miter[j];
        const Vec2 op = outer * miter[i], oq = outer * miter[j];
        if (core > 0.0) quad(p + cp, q + cq, q - cq, p - cp);
        fringe(p + cp, q + cq, q + oq, p + op, alpha);
        fringe(p - cp, q - cq, q - oq, p - op, alpha);
      }
    }
    if (w > 2.0 && !closed) {
      ellipse(pts.front(), 0.5 * w, 0.5 * w);
      ellipse(pts.back(), 0.5 * w, 0.5 * w);
    }
  }

  // A filled polygon that is star-shaped around `centre` (convex shapes, stars), anti-aliased.
  void polygon(const std::vector<Vec2>& pts, Vec2 centre) {
    const std::size_t n = pts.size();
    if (n < 3 || a_ == 0) return;
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = pts[i], b = pts[(i + 1) % n];
      area += a.x * b.y - b.x * a.y;
    }
    const double side = area > 0.0 ? 1.0 : -1.0;
    auto edge_normal = [&](Vec2 a, Vec2 b) {
      const Vec2 e = unit(b - a);
      return Vec2{side * e.y, -side * e.x};  // outward
    };
    std::vector<Vec2> inner(n), outer(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 prev = pts[(i + n - 1) % n], p = pts[i], next = pts[(i + 1) % n];
      const Vec2 n0 = edge_normal(prev, p), n1 = edge_normal(p, next);
      const double denom = std::max(1.0 + n0.dot(n1), 0.25);  // limits long miters
      const Vec2 m = (1.0 / denom) * (n0 + n1);
      inner[i] = p - kFringe * m;
      outer[i] = p + kFringe * m;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      tri(centre, inner[i], inner[j]);
      fringe(inner[i], inner[j], outer[j], outer[i], a_);
    }
  }

  // --- primitives ---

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
    polygon(corners, map(centre));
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
    const Vec2 left = base + half * perp(d), right = base - half * perp(d);
    polygon({q, left, right}, (1.0 / 3.0) * (q + left + right));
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
        polygon({{c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}, {c.x - r, c.y + r}},
                c);
        break;
      case MarkerShape::kDiamond:
        polygon({{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}}, c);
        break;
      case MarkerShape::kStar: {
        std::vector<Vec2> pts(10);
        for (int i = 0; i < 10; ++i) {
          const double t = -0.5 * std::numbers::pi + i * std::numbers::pi / 5.0;
          const double rr = (i % 2 == 0) ? r : 0.42 * r;
          pts[i] = {c.x + rr * std::cos(t), c.y + rr * std::sin(t)};
        }
        polygon(pts, c);
        break;
      }
      default:
        break;
    }
  }

  void add(const Marker& m) {
    const Vec2 c = map(m.at);
    const double r = 0.5 * m.size_px;
    const bool outlined = m.outline.a > 0.0f;
    if (m.shape == MarkerShape::kRing) {
      const double mid = r - 0.5 * m.line_px;
      if (outlined) {
        set_color(m.outline);
        ring(c, mid, mid, m.line_px + 2.0);
        end_primitive();  // the outline stays under the ring
      }
      set_color(m.color);
      ring(c, mid, mid, m.line_px);
      return;
    }
    if (m.shape == MarkerShape::kCross) {
      const double a = 0.7071 * r;
      const std::vector<Vec2> d1 = {{c.x - a, c.y - a}, {c.x + a, c.y + a}};
      const std::vector<Vec2> d2 = {{c.x - a, c.y + a}, {c.x + a, c.y - a}};
      if (outlined) {
        set_color(m.outline);
        stroke(d1, m.line_px + 2.0, false);
        stroke(d2, m.line_px + 2.0, false);
        end_primitive();
      }
      set_color(m.color);
      stroke(d1, m.line_px, false);
      stroke(d2, m.line_px, false);
      return;
    }
    if (outlined) {
      set_color(m.outline);
      marker_shape(m.shape, c, r + m.line_px);
      end_primitive();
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
  std::vector<Vertex> core_;
  std::vector<Vertex> fringe_;
};

}  // namespace

DrawList tessellate(const Scene& scene) {
  DrawList out;
  Tessellator(out, &scene.view).draw(scene.world);
  Tessellator(out, nullptr).draw(scene.overlay);
  return out;
}

}  // namespace pitch::render
