#pragma once
// PNG figures with cairo: a grid of 2-D panels with axes, lines, points,
// arrows, polygons, text and false-colour images. Panels record what is
// drawn; Figure::EncodePng() fits the axes to the data (unless limits are set) and
// renders. Used by the CLI and benchmarks for the pictures that come with
// their JSON figures.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace kg::viz {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};
// A qualitative palette (tab10); index wraps around.
Color Palette(int i);
inline const Color kBlack{0, 0, 0, 1};
inline const Color kGrey{0.6, 0.6, 0.6, 1};

class Panel {
 public:
  void SetTitle(std::string title) { title_ = std::move(title); }
  void SetLabels(std::string x, std::string y) {
    xlabel_ = std::move(x);
    ylabel_ = std::move(y);
  }
  void SetLimits(double xmin, double xmax, double ymin, double ymax) {
    limits_ = Eigen::Vector4d(xmin, xmax, ymin, ymax);
  }
  // Same data units per pixel on both axes (for geometry).
  void SetEqualAspect(bool on) { equal_aspect_ = on; }
  void SetLogY(bool on) { log_y_ = on; }

  // `label` non-empty adds a legend entry.
  void Line(const std::vector<double>& x, const std::vector<double>& y, Color c,
            double width_px = 1.5, const std::string& label = "");
  void Scatter(const std::vector<double>& x, const std::vector<double>& y, Color c,
               double radius_px = 2.0, const std::string& label = "");
  // Quiver: arrows from (x, y) along (u, v) times `scale` (data units).
  void Arrows(const std::vector<double>& x, const std::vector<double>& y,
              const std::vector<double>& u, const std::vector<double>& v, Color c,
              double scale = 1.0, double width_px = 1.0);
  void Polygon(const std::vector<double>& x, const std::vector<double>& y, Color fill, Color stroke,
               double width_px = 1.0);
  void Text(double x, double y, const std::string& text, Color c = kBlack, double size_px = 11.0);
  // A false-colour image covering [x0, x1] x [y0, y1] (row 0 at the top);
  // NaN pixels are drawn black. Values are mapped linearly from [vmin, vmax].
  void Image(const Eigen::MatrixXf& values, double x0, double x1, double y0, double y1, double vmin,
             double vmax);
  // Bars at x positions with heights y.
  void Bars(const std::vector<double>& x, const std::vector<double>& y, double width, Color c,
            const std::string& label = "");

 private:
  friend class Figure;
  enum class Kind { kLine, kScatter, kArrows, kPolygon, kText, kImage, kBars };
  struct Item {
    Kind kind;
    std::vector<double> x, y, u, v;
    Color c, c2;
    double width = 1, scale = 1;
    std::string text, label;
    Eigen::MatrixXf image;
    double vmin = 0, vmax = 1;
  };
  std::vector<Item> items_;
  std::string title_, xlabel_, ylabel_;
  std::optional<Eigen::Vector4d> limits_;
  bool equal_aspect_ = false;
  bool log_y_ = false;
};

class Figure {
 public:
  Figure(int width_px, int height_px, int rows = 1, int cols = 1);
  Panel& panel(int row = 0, int col = 0);
  void SetTitle(std::string title) { title_ = std::move(title); }
  // Renders the figure and returns it encoded as a PNG file's bytes (write
  // them with kg::WriteFileAtomically). Throws std::invalid_argument for bad
  // arguments anywhere in this header.
  std::string EncodePng() const;

 private:
  int width_, height_, rows_, cols_;
  std::vector<Panel> panels_;
  std::string title_;
};

}  // namespace kg::viz
