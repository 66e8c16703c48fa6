#include "models/kitchenware.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "models/convex_pieces.h"
#include "models/handle_tube.h"
#include "models/profile_curve.h"
#include "models/revolution_mesh.h"
#include "runtime/common/error.h"
#include "runtime/common/hash.h"

namespace kg {
namespace {

using Eigen::Vector2d;
using nlohmann::json;

// Bumped whenever a generator changes the geometry it produces for the same spec.
constexpr int kGeneratorVersion = 1;

// Sampling of every profile; recorded in each spec.
constexpr double kMaxStep = 0.008;     // metres
constexpr double kMaxArcAngle = 0.08;  // radians

ProfileSampling Sampling() {
  ProfileSampling s;
  s.max_step = kMaxStep;
  s.max_arc_angle = kMaxArcAngle;
  return s;
}

Eigen::Matrix2Xd Cell(const std::vector<Vector2d>& pts) {
  Eigen::Matrix2Xd m(2, static_cast<Eigen::Index>(pts.size()));
  for (size_t k = 0; k < pts.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = pts[k];
  return m;
}

// A convex cell of the profile and the number of wedges it is cut into.
struct CellSpec {
  Eigen::Matrix2Xd cell_rz;
  int wedges = 24;
};

void AddCellPieces(const std::vector<CellSpec>& cells, KitchenObject* obj) {
  for (const CellSpec& c : cells) {
    for (TriangleMesh& p : RevolvedCellPieces(c.cell_rz, c.wedges))
      obj->convex_pieces.push_back(std::move(p));
  }
}

void Finish(json spec, KitchenObject* obj) {
  spec["generator_version"] = kGeneratorVersion;
  spec["object"] = obj->name;
  spec["profile_max_step_m"] = kMaxStep;
  spec["profile_max_arc_angle_rad"] = kMaxArcAngle;
  obj->spec_json = spec.dump();
  obj->spec_hash = ToHex64(Fnv1a64(obj->spec_json));
  obj->height = BoundingBox(obj->mesh).max().z();
}

// A plain solid of revolution: profile, angular resolution, convex cells.
KitchenObject Revolved(const std::string& name, const ProfileCurve& curve, int num_angles,
                       const std::vector<CellSpec>& cells) {
  KitchenObject obj;
  obj.name = name;
  obj.mesh = BuildRevolutionMesh(curve.Sample(Sampling()).points_rz, num_angles).mesh;
  obj.analytic_volume = curve.RevolvedVolume();
  obj.nominal_diameter = 2.0 * curve.MaxRadius();
  AddCellPieces(cells, &obj);
  return obj;
}

// Removes vertices no face uses (the grid vertices inside the handle holes),
// keeping the order of the others.
void DropUnusedVertices(TriangleMesh* mesh) {
  std::vector<char> used(mesh->num_vertices(), 0);
  for (Eigen::Index f = 0; f < mesh->num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) used[mesh->faces(k, f)] = 1;
  }
  std::vector<int> new_index(mesh->num_vertices(), -1);
  int next = 0;
  for (size_t i = 0; i < used.size(); ++i) {
    if (used[i]) new_index[i] = next++;
  }
  Eigen::Matrix3Xd vertices(3, next);
  for (Eigen::Index i = 0; i < mesh->num_vertices(); ++i) {
    if (used[i]) vertices.col(new_index[i]) = mesh->vertices.col(i);
  }
  for (Eigen::Index f = 0; f < mesh->num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) mesh->faces(k, f) = new_index[mesh->faces(k, f)];
  }
  mesh->vertices = std::move(vertices);
}

// Millimetres as short text: 0.0025 -> "2.5", 0.082 -> "82".
std::string Mm(double metres) {
  std::ostringstream out;
  out << std::setprecision(4) << metres * 1000.0;
  return out.str();
}

// Ceramic mug, 82 mm across, 95 mm tall, 4 mm wall, 7 mm bottom, with a strap
// handle (16 x 8 mm section) on the +x side between z = 28 and 72 mm.
KitchenObject MakeMug() {
  const double R = 0.041, H = 0.095, wall = 0.004, bottom = 0.007;
  const double z_low = 0.028, z_up = 0.072, half_height = 0.004, reach = 0.024;
  const int num_angles = 64, wedges = 24, handle_segments = 16, handle_rings_per_piece = 2;

  // The outer wall is split at the rows the handle blocks need.
  ProfileCurve curve(0.0);
  curve.LineTo({R, 0.0});
  const int first_wall_segment = curve.num_segments();
  for (double z : {z_low - half_height, z_low, z_low + half_height, z_up - half_height, z_up,
                   z_up + half_height, H}) {
    curve.LineTo({R, z});
  }
  curve.LineTo({R - wall, H}).LineTo({R - wall, bottom}).LineTo({0.0, bottom});
  const ProfilePolyline poly = curve.Sample(Sampling());

  HandleTubeSpec handle;
  handle.lower_row = poly.segment_start[first_wall_segment + 2];  // start of (z_low -> z_low + h)
  handle.upper_row = poly.segment_start[first_wall_segment + 5];  // start of (z_up -> z_up + h)
  handle.half_rows = 1;
  handle.half_columns = 2;
  handle.reach = reach;
  handle.segments = handle_segments;
  RevolutionMesh body =
      BuildRevolutionMesh(poly.points_rz, num_angles, HandleHoleQuads(handle, num_angles));
  const HandleTube tube = AddHandleTube(handle, &body);

  KitchenObject obj;
  obj.name = "mug";
  obj.mesh = std::move(body.mesh);
  obj.analytic_volume = curve.RevolvedVolume() + tube.analytic_volume;
  obj.nominal_diameter = 2.0 * R;
  obj.symmetry = Symmetry::kContinuousZ;
  obj.symmetry_note =
      "declared symmetric about z to use the detector for symmetric objects: the handle (+x "
      "side, 6% of the surface) breaks the symmetry, so a detected mug's yaw is arbitrary and "
      "nothing downstream knows where its handle is";
  obj.description = "ceramic mug with a strap handle, " + Mm(2 * R) + " mm across, " + Mm(H) +
                    " mm tall, " + Mm(wall) + " mm wall";
  AddCellPieces({{Cell({{0, 0}, {R, 0}, {R, bottom}, {0, bottom}}), wedges},
                 {Cell({{R - wall, bottom}, {R, bottom}, {R, H}, {R - wall, H}}), wedges}},
                &obj);
  for (TriangleMesh& p : TubePieces(obj.mesh, tube.rings, handle_rings_per_piece)) {
    obj.convex_pieces.push_back(std::move(p));
  }
  DropUnusedVertices(&obj.mesh);
  obj.cavity_probes = {{0.0, 0.0, 0.5 * (bottom + H)}, {R - wall - 0.002, 0.0, 0.5 * (bottom + H)}};
  Finish({{"outer_radius", R},
          {"height", H},
          {"wall", wall},
          {"bottom", bottom},
          {"handle_z_low", z_low},
          {"handle_z_up", z_up},
          {"handle_half_height", half_height},
          {"handle_half_columns", handle.half_columns},
          {"handle_reach", reach},
          {"handle_segments", handle_segments},
          {"handle_rings_per_piece", handle_rings_per_piece},
          {"num_angles", num_angles},
          {"wedges", wedges}},
         &obj);
  return obj;
}

// Wine glass: foot 72 mm across, stem 7 mm thick, ellipsoidal bowl (semi-axes
// 42 x 60 mm, 2.5 mm wall) closing in to an 80 mm rim, 159 mm tall.
KitchenObject MakeWineGlass() {
  const double foot_r = 0.036, foot_edge = 0.003, foot_top = 0.008, stem_r = 0.0035;
  const double zc = 0.14, A = 0.042, B = 0.06, wall = 0.0025, phi_rim = 0.6 * M_PI;
  const double phi_base = 0.35;
  const int num_angles = 64, wedges = 16, axis_wedges = 24, bands = 4;
  const double phi_join = std::asin(stem_r / A);
  const Vector2d centre(0.0, zc);
  const auto outer = [&](double phi) {
    return Vector2d(A * std::sin(phi), zc - B * std::cos(phi));
  };
  const auto inner = [&](double phi) {
    return Vector2d((A - wall) * std::sin(phi), zc - (B - wall) * std::cos(phi));
  };
  const double z_join = outer(phi_join).y();

  ProfileCurve curve(0.0);
  curve.LineTo({foot_r, 0.0}).LineTo({foot_r, foot_edge}).LineTo({stem_r, foot_top});
  curve.LineTo({stem_r, z_join});
  curve.ArcTo(centre, A, B, phi_join, phi_rim);
  curve.LineTo(inner(phi_rim));
  curve.ArcTo(centre, A - wall, B - wall, phi_rim, 0.0);

  std::vector<CellSpec> cells = {
      {Cell({{0, 0}, {foot_r, 0}, {foot_r, foot_edge}, {stem_r, foot_top}, {0, foot_top}}),
       axis_wedges},
      {Cell({{0, foot_top}, {stem_r, foot_top}, {stem_r, z_join}, {0, z_join}}), axis_wedges},
      {Cell({{0, z_join}, {stem_r, z_join}, outer(phi_base), inner(phi_base), inner(0.0)}),
       axis_wedges}};
  for (int k = 0; k < bands; ++k) {
    const double p0 = phi_base + (phi_rim - phi_base) * k / bands;
    const double p1 = phi_base + (phi_rim - phi_base) * (k + 1) / bands;
    cells.push_back({Cell({outer(p0), outer(p1), inner(p1), inner(p0)}), wedges});
  }
  KitchenObject obj = Revolved("wine_glass", curve, num_angles, cells);
  obj.symmetry_note = "exact surface of revolution";
  obj.description = "wine glass, bowl " + Mm(2 * A) + " mm across, rim " +
                    Mm(2 * outer(phi_rim).x()) + " mm, " + Mm(outer(phi_rim).y()) + " mm tall, " +
                    Mm(wall) + " mm wall";
  obj.cavity_probes = {{0.0, 0.0, 0.5 * (inner(0.0).y() + inner(phi_rim).y())}};
  Finish({{"foot_radius", foot_r},
          {"foot_edge", foot_edge},
          {"foot_top", foot_top},
          {"stem_radius", stem_r},
          {"bowl_centre_z", zc},
          {"bowl_a", A},
          {"bowl_b", B},
          {"wall", wall},
          {"phi_rim", phi_rim},
          {"phi_base", phi_base},
          {"bands", bands},
          {"num_angles", num_angles},
          {"wedges", wedges},
          {"axis_wedges", axis_wedges}},
         &obj);
  return obj;
}

// 330 ml soda can: 66 mm across, 115.5 mm tall, chamfered bottom and neck; a
// closed (full) can, so one solid convex piece.
KitchenObject MakeSodaCan() {
  const double R = 0.033, bottom_r = 0.026, chamfer_z = 0.007, shoulder_z = 0.104, top_r = 0.027,
               H = 0.1155;
  const int num_angles = 64, axis_wedges = 32;
  ProfileCurve curve(0.0);
  curve.LineTo({bottom_r, 0.0}).LineTo({R, chamfer_z}).LineTo({R, shoulder_z}).LineTo({top_r, H});
  curve.LineTo({0.0, H});
  KitchenObject obj =
      Revolved("soda_can", curve, num_angles,
               {{Cell({{0, 0}, {bottom_r, 0}, {R, chamfer_z}, {R, shoulder_z}, {top_r, H}, {0, H}}),
                 axis_wedges}});
  obj.symmetry_note = "exact surface of revolution";
  obj.description = "330 ml soda can (closed), " + Mm(2 * R) + " mm across, " + Mm(H) + " mm tall";
  Finish({{"radius", R},
          {"bottom_radius", bottom_r},
          {"chamfer_z", chamfer_z},
          {"shoulder_z", shoulder_z},
          {"top_radius", top_r},
          {"height", H},
          {"num_angles", num_angles},
          {"axis_wedges", axis_wedges}},
         &obj);
  return obj;
}

// Tapered tumbler: 54 mm across the bottom, 80 mm across the rim, 100 mm tall,
// 2.5 mm wall, 5 mm bottom.
KitchenObject MakeTaperedCup() {
  const double Rb = 0.027, Rt = 0.040, H = 0.100, wall = 0.0025, bottom = 0.005;
  const int num_angles = 64, wedges = 24;
  const double r_at_bottom = Rb + (Rt - Rb) * bottom / H;  // outer radius at z = bottom
  ProfileCurve curve(0.0);
  curve.LineTo({Rb, 0.0})
      .LineTo({Rt, H})
      .LineTo({Rt - wall, H})
      .LineTo({r_at_bottom - wall, bottom});
  curve.LineTo({0.0, bottom});
  KitchenObject obj = Revolved(
      "tapered_cup", curve, num_angles,
      {{Cell({{0, 0}, {Rb, 0}, {r_at_bottom, bottom}, {0, bottom}}), wedges},
       {Cell({{r_at_bottom - wall, bottom}, {r_at_bottom, bottom}, {Rt, H}, {Rt - wall, H}}),
        wedges}});
  obj.symmetry_note = "exact surface of revolution";
  obj.description = "tapered cup, " + Mm(2 * Rb) + " mm across the bottom, " + Mm(2 * Rt) +
                    " mm across the rim, " + Mm(H) + " mm tall";
  obj.cavity_probes = {{0.0, 0.0, 0.5 * (bottom + H)}};
  Finish({{"bottom_radius", Rb},
          {"rim_radius", Rt},
          {"height", H},
          {"wall", wall},
          {"bottom", bottom},
          {"num_angles", num_angles},
          {"wedges", wedges}},
         &obj);
  return obj;
}

// Bowl: 150 mm across, 65 mm tall, elliptic wall 4 mm thick, flat foot 70 mm
// across, flat inner floor 5 mm above the table.
KitchenObject MakeBowl() {
  const double A = 0.075, H = 0.065, wall = 0.004, bottom = 0.005, foot_r = 0.035;
  const int num_angles = 64, wedges = 16, axis_wedges = 24, bands = 4;
  const double phi_foot = std::asin(foot_r / A);
  const double Bo = H / std::cos(phi_foot), Bi = Bo - wall;
  const double phi_floor = std::acos((H - bottom) / Bi);
  const Vector2d centre(0.0, H);
  const auto outer = [&](double phi) {
    return Vector2d(A * std::sin(phi), H - Bo * std::cos(phi));
  };
  const auto inner = [&](double phi) {
    return Vector2d((A - wall) * std::sin(phi), H - Bi * std::cos(phi));
  };

  ProfileCurve curve(0.0);
  curve.LineTo({foot_r, 0.0});
  curve.ArcTo(centre, A, Bo, phi_foot, M_PI / 2);
  curve.LineTo({A - wall, H});
  curve.ArcTo(centre, A - wall, Bi, M_PI / 2, phi_floor);
  curve.LineTo({0.0, bottom});

  std::vector<CellSpec> cells = {
      {Cell({{0, 0}, {foot_r, 0}, inner(phi_floor), {0, bottom}}), axis_wedges}};
  for (int k = 0; k < bands; ++k) {
    const double f = static_cast<double>(k) / bands, g = static_cast<double>(k + 1) / bands;
    const double o0 = phi_foot + (M_PI / 2 - phi_foot) * f,
                 o1 = phi_foot + (M_PI / 2 - phi_foot) * g;
    const double i0 = phi_floor + (M_PI / 2 - phi_floor) * f,
                 i1 = phi_floor + (M_PI / 2 - phi_floor) * g;
    cells.push_back({Cell({outer(o0), outer(o1), inner(i1), inner(i0)}), wedges});
  }
  KitchenObject obj = Revolved("bowl", curve, num_angles, cells);
  obj.symmetry_note = "exact surface of revolution";
  obj.description =
      "bowl, " + Mm(2 * A) + " mm across, " + Mm(H) + " mm tall, " + Mm(wall) + " mm wall";
  obj.cavity_probes = {{0.0, 0.0, 0.5 * (bottom + H)}};
  Finish({{"radius", A},
          {"height", H},
          {"wall", wall},
          {"bottom", bottom},
          {"foot_radius", foot_r},
          {"bands", bands},
          {"num_angles", num_angles},
          {"wedges", wedges},
          {"axis_wedges", axis_wedges}},
         &obj);
  return obj;
}

// Dinner plate: 260 mm across, 21 mm tall, flat well 140 mm across (6 mm
// thick), sloped rim 6 mm thick (vertically).
KitchenObject MakePlate() {
  const double R = 0.13, well_r = 0.07, well_top = 0.006, rim_inner_r = 0.12, rim_top = 0.021,
               edge_low = 0.018;
  const int num_angles = 96, wedges = 24, axis_wedges = 32;
  ProfileCurve curve(0.0);
  curve.LineTo({well_r, 0.0})
      .LineTo({R, edge_low})
      .LineTo({R, rim_top})
      .LineTo({rim_inner_r, rim_top});
  curve.LineTo({well_r, well_top}).LineTo({0.0, well_top});
  KitchenObject obj = Revolved(
      "plate", curve, num_angles,
      {{Cell({{0, 0}, {well_r, 0}, {well_r, well_top}, {0, well_top}}), axis_wedges},
       {Cell(
            {{well_r, 0}, {R, edge_low}, {R, rim_top}, {rim_inner_r, rim_top}, {well_r, well_top}}),
        wedges}});
  obj.symmetry_note = "exact surface of revolution";
  obj.description = "dinner plate, " + Mm(2 * R) + " mm across, " + Mm(rim_top) + " mm tall";
  obj.cavity_probes = {{0.0, 0.0, 0.5 * (well_top + rim_top)}};
  Finish({{"radius", R},
          {"well_radius", well_r},
          {"well_top", well_top},
          {"rim_inner_radius", rim_inner_r},
          {"rim_top", rim_top},
          {"edge_low", edge_low},
          {"num_angles", num_angles},
          {"wedges", wedges},
          {"axis_wedges", axis_wedges}},
         &obj);
  return obj;
}

const std::vector<std::pair<std::string, std::function<KitchenObject()>>>& Catalogue() {
  static const std::vector<std::pair<std::string, std::function<KitchenObject()>>> kCatalogue = {
      {"mug", MakeMug},          {"wine_glass", MakeWineGlass},
      {"soda_can", MakeSodaCan}, {"tapered_cup", MakeTaperedCup},
      {"bowl", MakeBowl},        {"plate", MakePlate}};
  return kCatalogue;
}

}  // namespace

std::vector<std::string> KitchenwareNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Catalogue()) names.push_back(name);
  return names;
}

KitchenObject MakeKitchenObject(const std::string& name) {
  for (const auto& [n, make] : Catalogue()) {
    if (n == name) return make();
  }
  std::string valid;
  for (const auto& [n, make] : Catalogue()) valid += (valid.empty() ? "" : ", ") + n;
  throw ArgumentError("MakeKitchenObject: unknown object '" + name + "' (valid: " + valid + ")");
}

}  // namespace kg
