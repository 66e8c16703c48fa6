#include "viz/figure.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace kg::viz {
namespace {

// Throws std::invalid_argument("<function>: <parts...>") unless `ok`.
template <typename... Parts>
void Check(const char* function, bool ok, const Parts&... parts) {
  if (ok) return;
  std::ostringstream message;
  message << function << ": ";
  (message << ... << parts);
  throw std::invalid_argument(message.str());
}

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Color Palette(int i) {
  static const Color kTab10[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                 {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                 {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                                 {0.09, 0.75, 0.81}};
  return kTab10[((i % 10) + 10) % 10];
}

void Panel::Line(const std::vector<double>& x, const std::vector<double>& y, Color c,
                 double width_px, const std::string& label) {
  Check(__func__, x.size() == y.size(), "x and y differ in length");
  items_.push_back({Kind::kLine, x, y, {}, {}, c, c, width_px, 1, "", label, {}, 0, 1});
}

void Panel::Scatter(const std::vector<double>& x, const std::vector<double>& y, Color c,
                    double radius_px, const std::string& label) {
  Check(__func__, x.size() == y.size(), "x and y differ in length");
  items_.push_back({Kind::kScatter, x, y, {}, {}, c, c, radius_px, 1, "", label, {}, 0, 1});
}

void Panel::Arrows(const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& u, const std::vector<double>& v, Color c,
                   double scale, double width_px) {
  Check(__func__, x.size() == y.size() && x.size() == u.size() && x.size() == v.size(),
        "arrays differ in length");
  items_.push_back({Kind::kArrows, x, y, u, v, c, c, width_px, scale, "", "", {}, 0, 1});
}

void Panel::Polygon(const std::vector<double>& x, const std::vector<double>& y, Color fill,
                    Color stroke, double width_px) {
  Check(__func__, x.size() == y.size(), "x and y differ in length");
  items_.push_back({Kind::kPolygon, x, y, {}, {}, fill, stroke, width_px, 1, "", "", {}, 0, 1});
}

void Panel::Text(double x, double y, const std::string& text, Color c, double size_px) {
  items_.push_back({Kind::kText, {x}, {y}, {}, {}, c, c, size_px, 1, text, "", {}, 0, 1});
}

void Panel::Image(const Eigen::MatrixXf& values, double x0, double x1, double y0, double y1,
                  double vmin, double vmax) {
  items_.push_back(
      {Kind::kImage, {x0, x1}, {y0, y1}, {}, {}, kBlack, kBlack, 1, 1, "", "", values, vmin, vmax});
}

void Panel::Bars(const std::vector<double>& x, const std::vector<double>& y, double width, Color c,
                 const std::string& label) {
  Check(__func__, x.size() == y.size(), "x and y differ in length");
  items_.push_back({Kind::kBars, x, y, {}, {}, c, c, width, 1, "", label, {}, 0, 1});
}

Figure::Figure(int width_px, int height_px, int rows, int cols)
    : width_(width_px), height_(height_px), rows_(rows), cols_(cols), panels_(rows * cols) {
  Check(__func__, width_px > 0 && height_px > 0, "figure size must be positive");
  Check(__func__, rows > 0 && cols > 0, "rows and cols must be positive");
}

Panel& Figure::panel(int row, int col) {
  Check(__func__, row >= 0 && row < rows_ && col >= 0 && col < cols_, "panel (", row, ", ", col,
        ") out of range");
  return panels_[row * cols_ + col];
}

namespace {

void SetColor(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// Viridis-like colormap from 5 anchors.
Color Colormap(double t) {
  static const Color kAnchors[] = {{0.267, 0.005, 0.329},
                                   {0.229, 0.322, 0.546},
                                   {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383},
                                   {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  const Color& a = kAnchors[i];
  const Color& b = kAnchors[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1};
}

double NiceStep(double range, int target_ticks) {
  const double raw = range / std::max(1, target_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double nice = norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10;
  return nice * mag;
}

std::string TickText(double v, double step) {
  char buf[32];
  if (std::abs(v) < step * 1e-6) v = 0;
  if (step >= 1) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
  } else {
    const int digits = std::min(6, static_cast<int>(std::ceil(-std::log10(step))));
    std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  }
  return buf;
}

struct Mapping {
  double x0, x1, y0, y1;  // data limits
  double px, py, pw, ph;  // plot area in pixels
  bool log_y;
  double X(double x) const { return px + (x - x0) / (x1 - x0) * pw; }
  double Y(double y) const {
    if (log_y) {
      const double ly = std::log10(std::max(y, 1e-300));
      return py + ph - (ly - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) * ph;
    }
    return py + ph - (y - y0) / (y1 - y0) * ph;
  }
};

}  // namespace

std::string Figure::EncodePng() const {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> ctx(cairo_create(surface.get()),
                                                         cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double top = title_.empty() ? 0 : 28;
  if (!title_.empty()) {
    cairo_set_font_size(cr, 16);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, title_.c_str(), &ext);
    SetColor(cr, kBlack);
    cairo_move_to(cr, (width_ - ext.width) / 2, 20);
    cairo_show_text(cr, title_.c_str());
  }
  const double cell_w = static_cast<double>(width_) / cols_;
  const double cell_h = (height_ - top) / rows_;
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const Panel& p = panels_[r * cols_ + c];
      if (p.items_.empty() && p.title_.empty()) continue;
      // Data limits.
      double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
      auto extend = [&](double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        if (p.log_y_ && y <= 0) return;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      };
      for (const auto& it : p.items_) {
        for (size_t i = 0; i < it.x.size(); ++i) {
          extend(it.x[i], it.y[i]);
          if (it.kind == Panel::Kind::kArrows)
            extend(it.x[i] + it.scale * it.u[i], it.y[i] + it.scale * it.v[i]);
          if (it.kind == Panel::Kind::kBars) {
            extend(it.x[i] - it.width / 2, 0.0);
            extend(it.x[i] + it.width / 2, it.y[i]);
          }
        }
      }
      if (p.limits_) {
        x0 = (*p.limits_)[0];
        x1 = (*p.limits_)[1];
        y0 = (*p.limits_)[2];
        y1 = (*p.limits_)[3];
      } else if (std::isfinite(x0)) {
        const double mx = 0.04 * std::max(x1 - x0, 1e-9), my = 0.04 * std::max(y1 - y0, 1e-9);
        x0 -= mx;
        x1 += mx;
        if (!p.log_y_) {
          y0 -= my;
          y1 += my;
        }
      }
      if (!std::isfinite(x0) || x1 <= x0) {
        x0 = 0;
        x1 = 1;
      }
      if (!std::isfinite(y0) || y1 <= y0) {
        y0 = p.log_y_ ? 1 : 0;
        y1 = p.log_y_ ? 10 : 1;
      }
      if (p.log_y_ && y1 / y0 < 10) y1 = y0 * 10;
      Mapping m{x0,          x1,          y0,      y1, c * cell_w + 58, top + r * cell_h + 24,
                cell_w - 74, cell_h - 62, p.log_y_};
      if (p.equal_aspect_) {
        const double sx = m.pw / (x1 - x0), sy = m.ph / (y1 - y0);
        const double s = std::min(sx, sy);
        const double cxd = (x0 + x1) / 2, cyd = (y0 + y1) / 2;
        m.x0 = cxd - m.pw / s / 2;
        m.x1 = cxd + m.pw / s / 2;
        m.y0 = cyd - m.ph / s / 2;
        m.y1 = cyd + m.ph / s / 2;
      }
      // Axes box and ticks.
      cairo_save(cr);
      cairo_set_line_width(cr, 1);
      SetColor(cr, kBlack);
      cairo_rectangle(cr, m.px, m.py, m.pw, m.ph);
      cairo_stroke(cr);
      cairo_set_font_size(cr, 10);
      const double xs = NiceStep(m.x1 - m.x0, 5);
      for (double t = std::ceil(m.x0 / xs) * xs; t <= m.x1 + 1e-12; t += xs) {
        const double X = m.X(t);
        cairo_move_to(cr, X, m.py + m.ph);
        cairo_line_to(cr, X, m.py + m.ph + 4);
        cairo_stroke(cr);
        const std::string s = TickText(t, xs);
        cairo_text_extents_t ext;
        cairo_text_extents(cr, s.c_str(), &ext);
        cairo_move_to(cr, X - ext.width / 2, m.py + m.ph + 15);
        cairo_show_text(cr, s.c_str());
      }
      if (p.log_y_) {
        for (double e = std::floor(std::log10(m.y0)); e <= std::log10(m.y1) + 1e-9; e += 1) {
          const double t = std::pow(10.0, e);
          if (t < m.y0 * 0.999) continue;
          const double Y = m.Y(t);
          cairo_move_to(cr, m.px - 4, Y);
          cairo_line_to(cr, m.px, Y);
          cairo_stroke(cr);
          char buf[16];
          std::snprintf(buf, sizeof(buf), "1e%d", static_cast<int>(e));
          cairo_move_to(cr, m.px - 40, Y + 3);
          cairo_show_text(cr, buf);
        }
      } else {
        const double ys = NiceStep(m.y1 - m.y0, 5);
        for (double t = std::ceil(m.y0 / ys) * ys; t <= m.y1 + 1e-12; t += ys) {
          const double Y = m.Y(t);
          cairo_move_to(cr, m.px - 4, Y);
          cairo_line_to(cr, m.px, Y);
          cairo_stroke(cr);
          const std::string s = TickText(t, ys);
          cairo_text_extents_t ext;
          cairo_text_extents(cr, s.c_str(), &ext);
          cairo_move_to(cr, m.px - 6 - ext.width, Y + 3);
          cairo_show_text(cr, s.c_str());
        }
      }
      cairo_set_font_size(cr, 12);
      if (!p.title_.empty()) {
        cairo_text_extents_t ext;
        cairo_text_extents(cr, p.title_.c_str(), &ext);
        cairo_move_to(cr, m.px + (m.pw - ext.width) / 2, m.py - 8);
        cairo_show_text(cr, p.title_.c_str());
      }
      if (!p.xlabel_.empty()) {
        cairo_text_extents_t ext;
        cairo_text_extents(cr, p.xlabel_.c_str(), &ext);
        cairo_move_to(cr, m.px + (m.pw - ext.width) / 2, m.py + m.ph + 30);
        cairo_show_text(cr, p.xlabel_.c_str());
      }
      if (!p.ylabel_.empty()) {
        cairo_text_extents_t ext;
        cairo_text_extents(cr, p.ylabel_.c_str(), &ext);
        cairo_save(cr);
        cairo_move_to(cr, m.px - 44, m.py + (m.ph + ext.width) / 2);
        cairo_rotate(cr, -M_PI / 2);
        cairo_show_text(cr, p.ylabel_.c_str());
        cairo_restore(cr);
      }
      // Contents, clipped to the plot area.
      cairo_rectangle(cr, m.px, m.py, m.pw, m.ph);
      cairo_clip(cr);
      for (const auto& it : p.items_) {
        switch (it.kind) {
          case Panel::Kind::kImage: {
            const int h = static_cast<int>(it.image.rows()), w = static_cast<int>(it.image.cols());
            if (h == 0 || w == 0) break;
            std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> img(
                cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), cairo_surface_destroy);
            cairo_surface_flush(img.get());
            unsigned char* data = cairo_image_surface_get_data(img.get());
            const int stride = cairo_image_surface_get_stride(img.get());
            for (int yy = 0; yy < h; ++yy) {
              auto* row = reinterpret_cast<std::uint32_t*>(data + yy * stride);
              for (int xx = 0; xx < w; ++xx) {
                const float v = it.image(yy, xx);
                Color col = std::isfinite(v)
                                ? Colormap((v - it.vmin) / std::max(1e-12, it.vmax - it.vmin))
                                : kBlack;
                row[xx] = (static_cast<std::uint32_t>(col.r * 255) << 16) |
                          (static_cast<std::uint32_t>(col.g * 255) << 8) |
                          static_cast<std::uint32_t>(col.b * 255);
              }
            }
            cairo_surface_mark_dirty(img.get());
            cairo_save(cr);
            const double X0 = m.X(it.x[0]), X1 = m.X(it.x[1]), Y0 = m.Y(it.y[1]), Y1 = m.Y(it.y[0]);
            cairo_translate(cr, X0, Y0);
            cairo_scale(cr, (X1 - X0) / w, (Y1 - Y0) / h);
            cairo_set_source_surface(cr, img.get(), 0, 0);
            cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
            cairo_paint(cr);
            cairo_restore(cr);
            break;
          }
          case Panel::Kind::kLine: {
            SetColor(cr, it.c);
            cairo_set_line_width(cr, it.width);
            bool pen = false;
            for (size_t i = 0; i < it.x.size(); ++i) {
              if (!std::isfinite(it.x[i]) || !std::isfinite(it.y[i])) {
                pen = false;
                continue;
              }
              if (pen) {
                cairo_line_to(cr, m.X(it.x[i]), m.Y(it.y[i]));
              } else {
                cairo_move_to(cr, m.X(it.x[i]), m.Y(it.y[i]));
                pen = true;
              }
            }
            cairo_stroke(cr);
            break;
          }
          case Panel::Kind::kScatter:
            SetColor(cr, it.c);
            for (size_t i = 0; i < it.x.size(); ++i) {
              if (!std::isfinite(it.x[i]) || !std::isfinite(it.y[i])) continue;
              cairo_arc(cr, m.X(it.x[i]), m.Y(it.y[i]), it.width, 0, 2 * M_PI);
              cairo_fill(cr);
            }
            break;
          case Panel::Kind::kArrows:
            SetColor(cr, it.c);
            cairo_set_line_width(cr, it.width);
            for (size_t i = 0; i < it.x.size(); ++i) {
              const double ax = m.X(it.x[i]), ay = m.Y(it.y[i]);
              const double bx = m.X(it.x[i] + it.scale * it.u[i]),
                           by = m.Y(it.y[i] + it.scale * it.v[i]);
              const double len = std::hypot(bx - ax, by - ay);
              if (!std::isfinite(len) || len < 1e-9) continue;
              cairo_move_to(cr, ax, ay);
              cairo_line_to(cr, bx, by);
              const double ux = (bx - ax) / len, uy = (by - ay) / len,
                           head = std::min(5.0, 0.4 * len);
              cairo_move_to(cr, bx, by);
              cairo_line_to(cr, bx - head * (ux - 0.5 * uy), by - head * (uy + 0.5 * ux));
              cairo_move_to(cr, bx, by);
              cairo_line_to(cr, bx - head * (ux + 0.5 * uy), by - head * (uy - 0.5 * ux));
              cairo_stroke(cr);
            }
            break;
          case Panel::Kind::kPolygon:
            if (it.x.empty()) break;
            cairo_move_to(cr, m.X(it.x[0]), m.Y(it.y[0]));
            for (size_t i = 1; i < it.x.size(); ++i) cairo_line_to(cr, m.X(it.x[i]), m.Y(it.y[i]));
            cairo_close_path(cr);
            SetColor(cr, it.c);
            cairo_fill_preserve(cr);
            SetColor(cr, it.c2);
            cairo_set_line_width(cr, it.width);
            cairo_stroke(cr);
            break;
          case Panel::Kind::kBars:
            SetColor(cr, it.c);
            for (size_t i = 0; i < it.x.size(); ++i) {
              const double xa = m.X(it.x[i] - it.width / 2), xb = m.X(it.x[i] + it.width / 2);
              const double ya = m.Y(it.y[i]), yb = m.Y(p.log_y_ ? m.y0 : 0.0);
              cairo_rectangle(cr, xa, std::min(ya, yb), xb - xa, std::abs(yb - ya));
              cairo_fill(cr);
            }
            break;
          case Panel::Kind::kText:
            SetColor(cr, it.c);
            cairo_set_font_size(cr, it.width);
            cairo_move_to(cr, m.X(it.x[0]), m.Y(it.y[0]));
            cairo_show_text(cr, it.text.c_str());
            break;
        }
      }
      // Legend, top-right.
      double ly = m.py + 14;
      cairo_set_font_size(cr, 10);
      for (const auto& it : p.items_) {
        if (it.label.empty()) continue;
        cairo_text_extents_t ext;
        cairo_text_extents(cr, it.label.c_str(), &ext);
        const double lx = m.px + m.pw - ext.width - 30;
        cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
        cairo_rectangle(cr, lx - 22, ly - 10, ext.width + 28, 14);
        cairo_fill(cr);
        SetColor(cr, it.c);
        cairo_rectangle(cr, lx - 18, ly - 6, 12, 6);
        cairo_fill(cr);
        SetColor(cr, kBlack);
        cairo_move_to(cr, lx, ly);
        cairo_show_text(cr, it.label.c_str());
        ly += 15;
      }
      cairo_restore(cr);
    }
  }
  cairo_surface_flush(surface.get());
  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), AppendToString, &png) !=
      CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("Figure::EncodePng: cairo could not encode the PNG");
  }
  return png;
}

}  // namespace kg::viz
