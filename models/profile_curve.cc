#include "models/profile_curve.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool ProfileSampling::IsValid(std::string* error) const {
  if (!(max_step > 0.0)) {
    *error = "max_step must be positive";
    return false;
  }
  if (!(max_arc_angle > 0.0 && max_arc_angle <= M_PI / 2)) {
    *error = "max_arc_angle must be in (0, pi/2]";
    return false;
  }
  return true;
}

Eigen::Vector2d ProfileCurve::Segment::At(double phi) const {
  return centre + Eigen::Vector2d(a * std::sin(phi), -b * std::cos(phi));
}

ProfileCurve::ProfileCurve(double z0) : end_(0.0, z0) {}

ProfileCurve& ProfileCurve::LineTo(const Eigen::Vector2d& p_rz) {
  KG_CHECK_ARG(p_rz.allFinite() && p_rz.x() >= 0.0, "point must be finite with r >= 0, got (",
               p_rz.x(), ", ", p_rz.y(), ")");
  KG_CHECK_ARG((p_rz - end_).norm() > 1e-12, "zero-length line at (", p_rz.x(), ", ", p_rz.y(),
               ")");
  Segment s;
  s.p0 = end_;
  s.p1 = p_rz;
  segments_.push_back(s);
  end_ = p_rz;
  return *this;
}

ProfileCurve& ProfileCurve::ArcTo(const Eigen::Vector2d& centre_rz, double a, double b, double phi0,
                                  double phi1) {
  KG_CHECK_ARG(a > 0.0 && b > 0.0, "semi-axes must be positive, got a = ", a, ", b = ", b);
  KG_CHECK_ARG(phi0 != phi1, "empty arc");
  Segment s;
  s.arc = true;
  s.centre = centre_rz;
  s.a = a;
  s.b = b;
  s.phi0 = phi0;
  s.phi1 = phi1;
  s.p0 = s.At(phi0);
  s.p1 = s.At(phi1);
  KG_CHECK_ARG((s.p0 - end_).norm() < 1e-9, "arc starts at (", s.p0.x(), ", ", s.p0.y(),
               ") but the curve ends at (", end_.x(), ", ", end_.y(), ")");
  s.p0 = end_;
  segments_.push_back(s);
  end_ = s.p1;
  return *this;
}

void ProfileCurve::CheckClosed() const {
  KG_CHECK_ARG(!segments_.empty(), "profile has no segments");
  KG_CHECK_ARG(std::abs(end_.x()) < 1e-12,
               "profile must end on the axis (r = 0), ends at r = ", end_.x());
}

double ProfileCurve::RevolvedVolume() const {
  CheckClosed();
  double v = 0.0;
  for (const Segment& s : segments_) {
    if (!s.arc) {
      const double r0 = s.p0.x(), r1 = s.p1.x();
      v += (s.p1.y() - s.p0.y()) * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    } else {
      // integral of (c + a sin t)^2 b sin t dt, t = phi.
      const double c = s.centre.x();
      const auto F = [&](double t) {
        return s.b * (c * c * (-std::cos(t)) + 2.0 * c * s.a * (t / 2.0 - std::sin(2.0 * t) / 4.0) +
                      s.a * s.a * (-std::cos(t) + std::pow(std::cos(t), 3) / 3.0));
      };
      v += F(s.phi1) - F(s.phi0);
    }
  }
  return M_PI * v;
}

double ProfileCurve::MaxRadius() const {
  double r = 0.0;
  for (const Segment& s : segments_) {
    r = std::max({r, s.p0.x(), s.p1.x()});
    if (s.arc) {
      // sin(phi) peaks at phi = pi/2 + 2 pi k.
      const double lo = std::min(s.phi0, s.phi1), hi = std::max(s.phi0, s.phi1);
      for (double t = M_PI / 2 + 2 * M_PI * std::ceil((lo - M_PI / 2) / (2 * M_PI)); t <= hi;
           t += 2 * M_PI) {
        r = std::max(r, s.At(t).x());
      }
    }
  }
  return r;
}

ProfilePolyline ProfileCurve::Sample(const ProfileSampling& sampling) const {
  CheckClosed();
  std::string error;
  KG_CHECK_ARG(sampling.IsValid(&error), "invalid sampling: ", error);
  std::vector<Eigen::Vector2d> pts{segments_.front().p0};
  ProfilePolyline out;
  for (const Segment& s : segments_) {
    out.segment_start.push_back(static_cast<int>(pts.size()) - 1);
    if (!s.arc) {
      const int n =
          std::max(1, static_cast<int>(std::ceil((s.p1 - s.p0).norm() / sampling.max_step)));
      for (int k = 1; k <= n; ++k)
        pts.push_back(s.p0 + (s.p1 - s.p0) * (static_cast<double>(k) / n));
    } else {
      const double sweep = std::abs(s.phi1 - s.phi0);
      const double length_bound = std::max(s.a, s.b) * sweep;
      const int n = std::max({1, static_cast<int>(std::ceil(sweep / sampling.max_arc_angle)),
                              static_cast<int>(std::ceil(length_bound / sampling.max_step))});
      for (int k = 1; k <= n; ++k) pts.push_back(s.At(s.phi0 + (s.phi1 - s.phi0) * k / n));
    }
    pts.back() = s.p1;
  }
  out.segment_start.push_back(static_cast<int>(pts.size()) - 1);
  out.points_rz.resize(2, static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) out.points_rz.col(static_cast<Eigen::Index>(i)) = pts[i];
  out.points_rz(0, 0) = 0.0;
  out.points_rz(0, out.points_rz.cols() - 1) = 0.0;
  return out;
}

}  // namespace kg
