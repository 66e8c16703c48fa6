#pragma once
// The generating curve of a solid of revolution: a chain of straight lines and
// elliptic arcs in the (r, z) half-plane (r = distance from the object z axis,
// metres), from a point on the axis to another point on the axis. Revolved
// about z it bounds a closed solid. The chain is traversed with the solid on
// its left (counter-clockwise in the (r, z) plane), e.g. for a can:
// (0, 0) -> (R, 0) -> (R, H) -> (0, H).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kg {

// How finely a ProfileCurve is turned into a polyline.
struct ProfileSampling {
  double max_step = 0.008;      // metres, longest polyline piece (lines and arcs)
  double max_arc_angle = 0.08;  // radians of ellipse parameter per arc piece
  bool IsValid(std::string* error) const;
};

// A sampled profile: the polyline and where each curve segment starts in it.
struct ProfilePolyline {
  Eigen::Matrix2Xd points_rz;      // (2 x M+1), metres; first and last have r = 0
  std::vector<int> segment_start;  // (S + 1) index of each segment's first point; last = M
};

class ProfileCurve {
 public:
  // Starts on the axis at height `z0` (metres).
  explicit ProfileCurve(double z0);

  // Straight line from the current end to `p_rz` (metres, r >= 0).
  ProfileCurve& LineTo(const Eigen::Vector2d& p_rz);
  // Elliptic arc p(phi) = centre + (a sin(phi), -b cos(phi)), phi from phi0 to
  // phi1 (radians; either direction). The arc must start at the current end
  // (within 1e-9 m): throws kg::ArgumentError otherwise, or when a, b <= 0.
  ProfileCurve& ArcTo(const Eigen::Vector2d& centre_rz, double a, double b, double phi0,
                      double phi1);

  // Current end point (metres).
  const Eigen::Vector2d& end() const { return end_; }
  int num_segments() const { return static_cast<int>(segments_.size()); }

  // Exact volume of the solid swept by the ideal curve (cubic metres):
  // pi * integral of r^2 dz along the chain, in closed form per segment.
  // Throws kg::ArgumentError unless the chain ends on the axis.
  double RevolvedVolume() const;
  // Largest r reached by the ideal curve (metres).
  double MaxRadius() const;
  // The polyline; throws kg::ArgumentError unless the chain ends on the axis
  // or when `sampling` is invalid.
  ProfilePolyline Sample(const ProfileSampling& sampling) const;

 private:
  struct Segment {
    bool arc = false;
    Eigen::Vector2d p0 = Eigen::Vector2d::Zero();      // start point
    Eigen::Vector2d p1 = Eigen::Vector2d::Zero();      // end point
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // arcs only
    double a = 0.0, b = 0.0, phi0 = 0.0, phi1 = 0.0;
    Eigen::Vector2d At(double phi) const;
  };
  void CheckClosed() const;

  Eigen::Vector2d end_;
  std::vector<Segment> segments_;
};

}  // namespace kg
