#include "view/view_page.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "runtime/common/error.h"
#include "view/base64.h"
#include "view/viewer_script.h"

namespace kg::view {
namespace {

// Floats and integers in the host's byte order (little-endian on every
// machine kgrasp builds for), as the page's typed arrays read them.
std::string FloatArray(const std::vector<float>& v) {
  return Base64(v.data(), v.size() * sizeof(float));
}

std::string Hex(Rgb c) {
  const auto byte = [](double x) {
    return static_cast<int>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
  };
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Column-major 4 x 4, as three.js's Matrix4.fromArray reads it.
nlohmann::json PoseArray(const Pose& X) {
  nlohmann::json out = nlohmann::json::array();
  const Eigen::Matrix4d m = X.matrix();
  for (int i = 0; i < 16; ++i) out.push_back(m.data()[i]);
  return out;
}

std::vector<float> Flatten(const Eigen::Matrix3Xd& m) {
  std::vector<float> out(m.size());
  for (Eigen::Index i = 0; i < m.size(); ++i) out[i] = static_cast<float>(m.data()[i]);
  return out;
}

// JSON that may sit inside a <script> element: every '<' (it can only be in
// a string) as the escape \u003c, so no "</script" or "<!--" ends or
// changes the element.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

constexpr const char* kStyle = R"css(
html, body { margin: 0; height: 100%; overflow: hidden; background: #fff;
  font: 13px/1.35 system-ui, sans-serif; color: #222; }
#kg-view { position: absolute; inset: 0; }
.kg-labels { position: absolute; top: 0; left: 0; }
.kg-label { font-weight: 600; font-size: 12px; background: rgba(255,255,255,0.75);
  padding: 1px 4px; border-radius: 3px; white-space: nowrap; }
#kg-panel { position: absolute; top: 8px; left: 8px; max-width: 340px; padding: 8px 10px;
  background: rgba(255,255,255,0.88); border: 1px solid #ccc; border-radius: 4px; }
#kg-panel h1 { font-size: 15px; margin: 0 0 4px; }
#kg-panel p { margin: 0 0 6px; color: #555; }
#kg-panel table { border-collapse: collapse; margin-bottom: 6px; }
#kg-panel td { padding: 0 8px 0 0; vertical-align: top; }
#kg-panel td:first-child { color: #666; }
#kg-panel label { display: block; }
.kg-slider input[type=range] { width: 100%; }
.kg-slider { margin-top: 6px; }
#kg-timeline { position: absolute; left: 8px; right: 8px; bottom: 8px; height: 26px;
  display: none; gap: 2px; }
.kg-stage { overflow: hidden; white-space: nowrap; font-size: 11px; padding: 5px 4px;
  color: #fff; border-radius: 3px; min-width: 8px; }
.kg-ok { background: #2b8a3e; }
.kg-failed { background: #c92a2a; }
#kg-footer { position: absolute; right: 8px; top: 8px; color: #888; font-size: 11px; }
)css";

// Runs before the viewer: any uncaught error is logged in a form the browser
// test looks for.
constexpr const char* kErrorHook =
    "window.addEventListener('error',function(e){console.log('kgrasp-view: error: '+e.message);});";

}  // namespace

Rgb PaletteColor(int i) {
  static const Rgb kTab10[] = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                               {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                               {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                               {0.090, 0.745, 0.812}};
  const int n = static_cast<int>(sizeof(kTab10) / sizeof(kTab10[0]));
  return kTab10[((i % n) + n) % n];
}

ViewPage::ViewPage(std::string title) : title_(std::move(title)) {
  data_["title"] = title_;
  data_["info"] = nlohmann::json::array();
  data_["groups"] = nlohmann::json::array();
  data_["timeline"] = nlohmann::json::array();
}

void ViewPage::SetSubtitle(std::string subtitle) { data_["subtitle"] = std::move(subtitle); }

void ViewPage::AddInfo(const std::string& key, const std::string& value) {
  data_["info"].push_back({key, value});
}

void ViewPage::SetCamera(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WT,
                         const Eigen::Vector3d& up) {
  KG_CHECK_ARG(p_WC.allFinite() && p_WT.allFinite() && up.allFinite() && up.norm() > 0,
               "camera position, target and up must be finite, up non-zero");
  data_["camera"] = {{"position", Vec(p_WC)}, {"target", Vec(p_WT)}, {"up", Vec(up)}};
}

void ViewPage::BeginGroup(const std::string& name, bool visible) {
  data_["groups"].push_back(
      {{"name", name}, {"visible", visible}, {"items", nlohmann::json::array()}});
}

nlohmann::json& ViewPage::Items() {
  if (data_["groups"].empty()) BeginGroup("scene");
  ++items_;
  return data_["groups"].back()["items"];
}

void ViewPage::AddMesh(const TriangleMesh& mesh_F, const Pose& X_WF, Rgb color, double opacity,
                       bool edges) {
  KG_CHECK_ARG(opacity > 0 && opacity <= 1, "opacity must be in (0, 1], got ", opacity);
  std::vector<std::uint32_t> indices(mesh_F.faces.size());
  for (Eigen::Index i = 0; i < mesh_F.faces.size(); ++i) {
    const int v = mesh_F.faces.data()[i];
    KG_CHECK_ARG(v >= 0 && v < mesh_F.num_vertices(), "face index ", v, " out of range");
    indices[i] = static_cast<std::uint32_t>(v);
  }
  nlohmann::json item = {{"type", "mesh"},
                         {"positions", FloatArray(Flatten(mesh_F.vertices))},
                         {"indices", Base64(indices.data(), indices.size() * 4)},
                         {"color", Hex(color)},
                         {"opacity", opacity},
                         {"pose", PoseArray(X_WF)}};
  if (edges) item["edges"] = "#333333";
  Items().push_back(std::move(item));
}

void ViewPage::AddPoints(const Eigen::Matrix3Xf& p_W, const Eigen::Matrix3Xf& colors, Rgb color,
                         double size_m) {
  KG_CHECK_ARG(colors.cols() == 0 || colors.cols() == p_W.cols(), "colors: expected 0 or ",
               p_W.cols(), " columns, got ", colors.cols());
  KG_CHECK_ARG(size_m > 0, "size_m must be > 0, got ", size_m);
  nlohmann::json item = {{"type", "points"},
                         {"positions", Base64(p_W.data(), p_W.size() * sizeof(float))},
                         {"color", Hex(color)},
                         {"size", size_m}};
  if (colors.cols() > 0) {
    std::vector<std::uint8_t> bytes(colors.size());
    for (Eigen::Index i = 0; i < colors.size(); ++i)
      bytes[i] =
          static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(colors.data()[i], 0.f, 1.f)));
    item["colors"] = Base64(bytes.data(), bytes.size());
  }
  Items().push_back(std::move(item));
}

void ViewPage::AddBoxes(const std::vector<OrientedBox>& boxes_F, const Pose& X_WF, Rgb color,
                        double opacity) {
  std::vector<float> centers, rotations, half;
  for (const OrientedBox& b : boxes_F) {
    for (int k = 0; k < 3; ++k) {
      centers.push_back(static_cast<float>(b.center()[k]));
      half.push_back(static_cast<float>(b.half_extents[k]));
      for (int j = 0; j < 3; ++j) rotations.push_back(static_cast<float>(b.X_FB.linear()(k, j)));
    }
  }
  Items().push_back({{"type", "boxes"},
                     {"centers", FloatArray(centers)},
                     {"rotations", FloatArray(rotations)},
                     {"half", FloatArray(half)},
                     {"color", Hex(color)},
                     {"opacity", opacity},
                     {"pose", PoseArray(X_WF)}});
}

void ViewPage::AddPolyline(const Eigen::Matrix3Xd& p_W, Rgb color, bool dashed) {
  double length = 0;
  for (Eigen::Index i = 1; i < p_W.cols(); ++i) length += (p_W.col(i) - p_W.col(i - 1)).norm();
  Items().push_back({{"type", "polyline"},
                     {"positions", FloatArray(Flatten(p_W))},
                     {"color", Hex(color)},
                     {"dashed", dashed},
                     {"dash", std::max(length / 100.0, 1e-4)}});
}

void ViewPage::AddLabel(const Eigen::Vector3d& p_W, const std::string& text, Rgb color) {
  Items().push_back(
      {{"type", "label"}, {"position", Vec(p_W)}, {"text", text}, {"color", Hex(color)}});
}

void ViewPage::AddPlane(const Eigen::Vector3d& n_W, const Eigen::Vector3d& p_W, double size_m,
                        Rgb color, double opacity) {
  KG_CHECK_ARG(n_W.norm() > 0 && size_m > 0, "the plane needs a non-zero normal and a size > 0");
  Items().push_back({{"type", "plane"},
                     {"normal", Vec(n_W.normalized())},
                     {"center", Vec(p_W)},
                     {"size", size_m},
                     {"color", Hex(color)},
                     {"opacity", opacity}});
}

void ViewPage::AddArrow(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double length_m,
                        Rgb color) {
  KG_CHECK_ARG(d_W.norm() > 0 && length_m > 0, "the arrow needs a direction and a length > 0");
  Items().push_back({{"type", "arrow"},
                     {"origin", Vec(p_W)},
                     {"direction", Vec(d_W.normalized())},
                     {"length", length_m},
                     {"color", Hex(color)}});
}

void ViewPage::AddGrasps(const std::vector<Grasp>& grasps_F, const Pose& X_WF,
                         const Wsg50Geometry& gripper, int shown) {
  std::vector<float> poses, widths, scores;
  for (const Grasp& g : grasps_F) {
    const Eigen::Quaterniond q(g.X_OG.linear());
    const Eigen::Vector3d p = g.X_OG.translation();
    for (const double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()})
      poses.push_back(static_cast<float>(v));
    widths.push_back(static_cast<float>(std::clamp(g.width, 0.0, gripper.max_opening)));
    scores.push_back(static_cast<float>(g.score));
  }
  const OrientedBox palm = gripper.PalmBox();
  const OrientedBox finger = gripper.FingerBox(Finger::kA, 0.0);
  Items().push_back({{"type", "grasps"},
                     {"poses", FloatArray(poses)},
                     {"widths", FloatArray(widths)},
                     {"scores", FloatArray(scores)},
                     {"palm", {{"center", Vec(palm.center())}, {"half", Vec(palm.half_extents)}}},
                     {"finger", {{"half", Vec(finger.half_extents)}, {"z", finger.center().z()}}},
                     {"shown", std::clamp(shown, 0, static_cast<int>(grasps_F.size()))},
                     {"pose", PoseArray(X_WF)}});
}

void ViewPage::AddStage(const std::string& name, double start_s, double end_s, bool ok) {
  KG_CHECK_ARG(std::isfinite(start_s) && std::isfinite(end_s) && end_s >= start_s, "stage '", name,
               "': expected start_s <= end_s, got ", start_s, " and ", end_s);
  data_["timeline"].push_back({{"name", name}, {"start", start_s}, {"end", end_s}, {"ok", ok}});
}

std::string ViewPage::Html() const {
  std::string html;
  const std::string data = ScriptSafe(data_.dump());
  const std::string_view script = ViewerScript();
  html.reserve(data.size() + script.size() + 4096);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  html += EscapeHtml(title_);
  html += "</title>\n<style>";
  html += kStyle;
  html += "</style>\n<script>";
  html += kErrorHook;
  html +=
      "</script>\n</head>\n<body>\n<div id=\"kg-view\"></div>\n<div id=\"kg-panel\"></div>\n"
      "<div id=\"kg-timeline\"></div>\n<div id=\"kg-footer\">kgrasp view, three.js ";
  html += ThreeJsVersion();
  html +=
      "; drag to turn, wheel to zoom, right-drag to pan; metres</div>\n"
      "<script id=\"kg-data\" type=\"application/json\">";
  html += data;
  html += "</script>\n<script>";
  html += script;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace kg::view
