#include "sim/physics/world_mjcf.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "runtime/common/error.h"

namespace kg {
namespace {

// Collision bits (MuJoCo collides a pair when contype1 & conaffinity2 or
// contype2 & conaffinity1 is non-zero).
constexpr int kObjectBit = 1;
constexpr int kRobotBit = 2;
constexpr int kTablePlaneBit = 4;
constexpr int kTableBoxBit = 8;

// Capsule radius (m) and mass (kg) of each LWR link. Assumptions sized on
// the LWR 4+ (about 16 kg with its base; links about 0.12-0.14 m across).
constexpr double kLinkRadius[kArmDof] = {0.07, 0.07, 0.07, 0.07, 0.06, 0.06, 0.045};
constexpr double kLinkMass[kArmDof] = {2.7, 2.7, 2.5, 2.4, 1.7, 1.6, 0.3};
constexpr double kBaseRadius = 0.08;  // m, the fixed base column

std::string Num(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(12) << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

// pos="..." quat="w x y z" of a pose.
std::string PosQuat(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  std::ostringstream s;
  s << std::setprecision(12) << "pos=\"" << Vec(X.translation()) << "\" quat=\"" << q.w() << " "
    << q.x() << " " << q.y() << " " << q.z() << "\"";
  return s.str();
}

std::string Contype(int contype, int conaffinity) {
  return "contype=\"" + std::to_string(contype) + "\" conaffinity=\"" +
         std::to_string(conaffinity) + "\"";
}

void WriteMesh(std::ostream& out, const std::string& name, const TriangleMesh& mesh) {
  out << "    <mesh name=\"" << name << "\" vertex=\"" << std::setprecision(9);
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.col(v);
    out << (v ? " " : "") << p.x() << " " << p.y() << " " << p.z();
  }
  out << "\"/>\n";
}

std::string PieceName(int i, size_t k) { return ObjectBodyName(i) + "_piece_" + std::to_string(k); }

void WriteBox(std::ostream& out, const std::string& name, const OrientedBox& box,
              const std::string& extra) {
  out << "<geom name=\"" << name << "\" type=\"box\" size=\"" << Vec(box.half_extents) << "\" "
      << PosQuat(box.X_FB) << " " << extra << "/>\n";
}

}  // namespace

std::string ObjectBodyName(int i) { return "object_" + std::to_string(i); }
std::string ArmJointName(int k) { return "joint_" + std::to_string(k); }
std::string ArmActuatorName(int k) { return "joint_" + std::to_string(k) + "_servo"; }
std::string FingerJointName(Finger f) {
  return f == Finger::kA ? "finger_a_slide" : "finger_b_slide";
}
std::string FingerActuatorName(Finger f) {
  return f == Finger::kA ? "finger_a_motor" : "finger_b_motor";
}
std::string FingerBodyName(Finger f) { return f == Finger::kA ? "finger_a" : "finger_b"; }

std::string WorldMjcf(const Scene& scene, const ArmModel& arm, const SimWorldOptions& opt) {
  std::string why;
  KG_CHECK_ARG(opt.IsValid(&why), "invalid SimWorldOptions: ", why);
  KG_CHECK_ARG(arm.IsValid(&why), "invalid arm model: ", why);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    KG_CHECK_ARG(!o.geometry.convex_pieces.empty(), "object ", i, " ('", o.name,
                 "') has no convex pieces: load its collision geometry first");
    for (const TriangleMesh& piece : o.geometry.convex_pieces) {
      KG_CHECK_ARG(piece.num_vertices() >= 4 && piece.vertices.allFinite(), "object ", i, " ('",
                   o.name, "') has a convex piece with fewer than 4 vertices or non-finite ones");
    }
  }
  const Table& table = scene.table;
  const Wsg50Geometry& g = opt.gripper;
  // An imported object of ~100 pieces resting on the table touches it with
  // many of them at once: room for two contacts per piece beyond nconmax.
  int pieces = 0;
  for (const SceneObject& o : scene.objects)
    pieces += static_cast<int>(o.geometry.convex_pieces.size());
  const int nconmax = std::max(opt.nconmax, 100 + 2 * pieces);

  std::ostringstream out;
  out << std::setprecision(12);
  out << "<mujoco model=\"kgrasp_world\">\n"
      << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"true\"/>\n"
      << "  <option timestep=\"" << opt.timestep << "\" cone=\"elliptic\" impratio=\""
      << opt.impratio << "\" integrator=\"Euler\" gravity=\"0 0 -9.81\"/>\n"
      << "  <size njmax=\"" << opt.njmax << "\" nconmax=\"" << nconmax << "\"/>\n"
      << "  <default>\n"
      << "    <geom friction=\"" << opt.friction << " 0.005 0.0001\" condim=\"3\" solref=\""
      << opt.contact_timeconst << " 1\" solimp=\"0.95 0.99 0.001\"/>\n"
      << "  </default>\n";

  out << "  <asset>\n";
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& pieces = scene.objects[i].geometry.convex_pieces;
    for (size_t k = 0; k < pieces.size(); ++k)
      WriteMesh(out, PieceName(static_cast<int>(i), k), pieces[k]);
  }
  out << "  </asset>\n";

  out << "  <worldbody>\n";
  // Table: the top plane (objects) and the solid box (robot).
  const Eigen::Vector3d top_centre(table.centre.x(), table.centre.y(), table.height);
  out << "    <geom name=\"" << kTableTopGeomName << "\" type=\"plane\" pos=\"" << Vec(top_centre)
      << "\" size=\"" << 0.5 * table.size.x() << " " << 0.5 * table.size.y() << " 0.01\" "
      << Contype(kTablePlaneBit, 0) << "/>\n";
  out << "    <geom name=\"" << kTableGeomName << "\" type=\"box\" pos=\""
      << Vec(top_centre - Eigen::Vector3d(0, 0, 0.5 * table.thickness)) << "\" size=\""
      << 0.5 * table.size.x() << " " << 0.5 * table.size.y() << " " << 0.5 * table.thickness
      << "\" " << Contype(kTableBoxBit, kRobotBit) << "/>\n";

  // Objects.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const int ii = static_cast<int>(i);
    out << "    <body name=\"" << ObjectBodyName(ii) << "\" " << PosQuat(scene.objects[i].X_WO)
        << ">\n"
        << "      <freejoint name=\"" << ObjectBodyName(ii) << "_free\"/>\n";
    for (size_t k = 0; k < scene.objects[i].geometry.convex_pieces.size(); ++k) {
      out << "      <geom name=\"" << PieceName(ii, k) << "\" type=\"mesh\" mesh=\""
          << PieceName(ii, k) << "\" density=\"" << opt.object_density << "\" "
          << Contype(kObjectBit, kObjectBit | kRobotBit | kTablePlaneBit) << "/>\n";
    }
    out << "    </body>\n";
  }

  // Arm: body k is link k, its frame DH frame k-1 (joint k turns about its z).
  const std::string robot = Contype(kRobotBit, kObjectBit | kTableBoxBit);
  out << "    <body name=\"arm_base\" " << PosQuat(scene.X_WB) << ">\n";
  const double base_top = std::min(0.11, 0.5 * arm.dh[0].d);
  out << "      <geom name=\"arm_base\" type=\"cylinder\" size=\"" << kBaseRadius << " "
      << 0.5 * base_top << "\" pos=\"0 0 " << 0.5 * base_top << "\" " << robot << "/>\n";
  std::string indent = "      ";
  for (int k = 1; k <= kArmDof; ++k) {
    const Pose X_parent = k == 1 ? Pose::Identity() : DhTransform(arm.dh[k - 2], 0.0);
    out << indent << "<body name=\"link_" << k << "\" " << PosQuat(X_parent) << ">\n";
    indent += "  ";
    out << indent << "<joint name=\"" << ArmJointName(k)
        << "\" type=\"hinge\" axis=\"0 0 1\" range=\"" << arm.limits.lower[k - 1] << " "
        << arm.limits.upper[k - 1] << "\" damping=\"" << opt.arm_damping[k - 1] << "\" armature=\""
        << opt.arm_armature[k - 1] << "\"/>\n";
    const Eigen::Vector3d p_next = DhTransform(arm.dh[k - 1], 0.0).translation();
    const Eigen::Vector3d p_from =
        k == 1 ? Eigen::Vector3d(0, 0, base_top + kLinkRadius[0]) : Eigen::Vector3d::Zero();
    if ((p_next - p_from).norm() > 1e-6) {
      out << indent << "<geom name=\"link_" << k << "\" type=\"capsule\" size=\""
          << kLinkRadius[k - 1] << "\" fromto=\"" << Vec(p_from) << " " << Vec(p_next)
          << "\" mass=\"" << kLinkMass[k - 1] << "\" " << robot << "/>\n";
    } else {
      out << indent << "<geom name=\"link_" << k << "\" type=\"sphere\" size=\""
          << kLinkRadius[k - 1] << "\" mass=\"" << kLinkMass[k - 1] << "\" " << robot << "/>\n";
    }
  }
  // The WSG 50 on the flange F (axes parallel to the tool frame G).
  const Pose X_FG = g.X_GF().inverse();
  const double palm_mass = g.mass - 2.0 * opt.finger_mass;
  out << indent << "<body name=\"" << kGripperBodyName << "\" "
      << PosQuat(DhTransform(arm.dh[kArmDof - 1], 0.0)) << ">\n";
  indent += "  ";
  WriteBox(out << indent, "palm", g.PalmBox().Transformed(X_FG),
           "mass=\"" + Num(palm_mass) + "\" " + robot);
  const std::string pad = robot + " condim=\"4\" friction=\"" + Num(opt.friction) + " " +
                          Num(opt.finger_torsional_friction) + " 0.0001\"";
  for (const Finger f : {Finger::kA, Finger::kB}) {
    // Joint value = travel inward from the fully open position, 0..max_opening/2.
    const Eigen::Vector3d axis = X_FG.linear() * Wsg50Geometry::ClosingDirection(f);
    out << indent << "<body name=\"" << FingerBodyName(f) << "\">\n";
    out << indent << "  <joint name=\"" << FingerJointName(f) << "\" type=\"slide\" axis=\""
        << Vec(axis) << "\" range=\"0 " << 0.5 * g.max_opening
        << "\" damping=\"2\" armature=\"0.01\"/>\n";
    const OrientedBox finger = g.FingerBox(f, g.max_opening).Transformed(X_FG);
    const int along = opt.finger_cells_along, across = opt.finger_cells_across;
    const double cell_mass = opt.finger_mass / (along * across);
    OrientedBox cell = finger;
    cell.half_extents.y() /= across;
    cell.half_extents.z() /= along;
    for (int i = 0; i < along; ++i) {
      for (int j = 0; j < across; ++j) {
        const Eigen::Vector3d p_BC(0.0, (2 * j + 1 - across) * cell.half_extents.y(),
                                   (2 * i + 1 - along) * cell.half_extents.z());
        cell.X_FB = finger.X_FB * Translation(p_BC);
        WriteBox(out << indent << "  ",
                 FingerBodyName(f) + "_pad_" + std::to_string(i * across + j), cell,
                 "mass=\"" + Num(cell_mass) + "\" " + pad);
      }
    }
    out << indent << "</body>\n";
  }
  indent.resize(indent.size() - 2);
  out << indent << "</body>\n";
  for (int k = kArmDof; k >= 1; --k) {
    indent.resize(indent.size() - 2);
    out << indent << "</body>\n";
  }
  out << "    </body>\n";
  out << "  </worldbody>\n";

  out << "  <actuator>\n";
  for (int k = 1; k <= kArmDof; ++k) {
    out << "    <position name=\"" << ArmActuatorName(k) << "\" joint=\"" << ArmJointName(k)
        << "\" kp=\"" << opt.arm_kp[k - 1] << "\" ctrlrange=\"" << arm.limits.lower[k - 1] << " "
        << arm.limits.upper[k - 1] << "\" forcerange=\"" << -opt.arm_max_torque[k - 1] << " "
        << opt.arm_max_torque[k - 1] << "\"/>\n";
  }
  for (const Finger f : {Finger::kA, Finger::kB}) {
    out << "    <motor name=\"" << FingerActuatorName(f) << "\" joint=\"" << FingerJointName(f)
        << "\" ctrlrange=\"" << -g.max_force << " " << g.max_force << "\"/>\n";
  }
  out << "  </actuator>\n";
  out << "</mujoco>\n";
  return out.str();
}

}  // namespace kg
