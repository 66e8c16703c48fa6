#include "learn/demos_io/demo_frames.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "runtime/common/bounded_line.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

double PathLength(const Demo& d) {
  double s = 0;
  for (int i = 1; i < d.x.cols(); ++i) s += (d.x.col(i) - d.x.col(i - 1)).norm();
  return s;
}

// Unit mean direction of motion over the last `length` of the path (the
// chord from the first sample within that length to the end point).
Eigen::Vector3d FinalDirection(const Demo& d, double length) {
  const int N = static_cast<int>(d.x.cols());
  double s = 0;
  int i = N - 1;
  while (i > 0 && s < length) {
    s += (d.x.col(i) - d.x.col(i - 1)).norm();
    --i;
  }
  const Eigen::Vector3d chord = d.x.col(N - 1).head<3>() - d.x.col(i).head<3>();
  return chord.norm() > 0 ? Eigen::Vector3d(chord.normalized()) : Eigen::Vector3d::Zero();
}

std::string Where(const DemoSet& set, const Demo& d) {
  return set.source + ":" + std::to_string(d.first_line) + ": demo " + std::to_string(d.id);
}

void Transform(Demo* d, const Eigen::Matrix3d& R_BG, const Eigen::Vector3d& p_BG) {
  d->x = R_BG.transpose() * (d->x.colwise() - p_BG);
  d->xdot = R_BG.transpose() * d->xdot;
}

}  // namespace

void ShiftToEndPoints(DemoSet* set) {
  for (Demo& d : set->demos) {
    const Eigen::VectorXd end = d.x.col(d.x.cols() - 1);
    d.x.colwise() -= end;
  }
}

void CheckDemosEndAt(const DemoSet& set, const Eigen::VectorXd& target, double relative_tolerance) {
  KG_CHECK_ARG(target.size() == set.dim(), "target has size ", target.size(), ", expected ",
               set.dim());
  for (const Demo& d : set.demos) {
    const double dist = (d.x.col(d.x.cols() - 1) - target).norm();
    const double path = PathLength(d);
    if (dist > relative_tolerance * path) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    " ends %.4g from the target, %.0f %% of its path (more than %.0f %%): a model "
                    "with this attractor cannot follow it; give the demos' own end point (omit "
                    "--target) or the right target",
                    dist, 100 * dist / std::max(path, 1e-300), 100 * relative_tolerance);
      throw InputError(Where(set, d) + buf);
    }
  }
}

void ToGraspFrameFromEnd(DemoSet* set, double approach_length) {
  KG_CHECK_ARG(set->dim() == 3, "grasp frames need 3-D demos, got ", set->dim(), "-D");
  for (Demo& d : set->demos) {
    const Eigen::Vector3d z = FinalDirection(d, approach_length);
    if (z.norm() == 0) throw InputError(Where(*set, d) + ": does not move at its end");
    Eigen::Vector3d ref = Eigen::Vector3d::UnitX();
    if (std::abs(ref.dot(z)) > std::cos(10.0 * M_PI / 180)) ref = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d x = (ref - ref.dot(z) * z).normalized();
    Eigen::Matrix3d R;
    R << x, z.cross(x), z;
    Transform(&d, R, d.x.col(d.x.cols() - 1));
  }
}

void ToGraspFrameFromPoses(DemoSet* set, const std::filesystem::path& poses) {
  KG_CHECK_ARG(set->dim() == 3, "grasp frames need 3-D demos, got ", set->dim(), "-D");
  std::ifstream in(poses);
  if (!in) throw InputError(poses.string() + ": cannot open the grasp pose file");
  std::string line;
  int number = 0;
  std::map<int, Eigen::Isometry3d> pose;
  while (GetBoundedLine(in, &line, poses.string(), number + 1)) {
    ++number;
    if (number == 1) {
      if (line.rfind("demo,x,y,z,qw,qx,qy,qz", 0) != 0) {
        throw InputError(poses.string() + ":1: expected the header demo,x,y,z,qw,qx,qy,qz");
      }
      continue;
    }
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(value)) {
        throw InputError(poses.string() + ":" + std::to_string(number) + ": '" + cell +
                         "' is not a number");
      }
      v.push_back(value);
    }
    if (v.size() != 8) {
      throw InputError(poses.string() + ":" + std::to_string(number) + ": expected 8 values, got " +
                       std::to_string(v.size()));
    }
    const Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
    if (std::abs(q.norm() - 1) > 1e-3) {
      throw InputError(poses.string() + ":" + std::to_string(number) +
                       ": the quaternion is not of unit length");
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    pose[static_cast<int>(v[0])] = T;
  }
  for (Demo& d : set->demos) {
    const auto it = pose.find(d.id);
    if (it == pose.end()) {
      throw InputError(poses.string() + ": no grasp pose for demo " + std::to_string(d.id) +
                       " of " + set->source);
    }
    Transform(&d, it->second.linear(), it->second.translation());
  }
}

GraspFrameCheck CheckGraspFrame(const DemoSet& set, double approach_length, double end_tolerance,
                                double max_angle_deg) {
  KG_CHECK_ARG(set.dim() == 3, "grasp frames need 3-D demos, got ", set.dim(), "-D");
  GraspFrameCheck check;
  for (const Demo& d : set.demos) {
    const double path = PathLength(d);
    const double end = d.x.col(d.x.cols() - 1).norm();
    check.max_end_distance = std::max(check.max_end_distance, end);
    if (end > end_tolerance * path) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    " ends %.4g from the grasp point (the origin of the grasp frame); demos "
                    "recorded in the robot base frame need --frame end (or --frame poses P.csv)",
                    end);
      throw InputError(Where(set, d) + buf);
    }
    const Eigen::Vector3d z = FinalDirection(d, approach_length);
    const double angle = std::acos(std::clamp(z.z(), -1.0, 1.0)) * 180 / M_PI;
    check.max_approach_angle_deg = std::max(check.max_approach_angle_deg, angle);
    if (!(angle <= max_angle_deg)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    " approaches at %.1f deg from +z_G over its last %.3g (at most %.0f allowed): "
                    "the gripper must come from negative z_G; demos recorded in the robot base "
                    "frame need --frame end (or --frame poses P.csv)",
                    angle, approach_length, max_angle_deg);
      throw InputError(Where(set, d) + buf);
    }
  }
  return check;
}

}  // namespace kg
