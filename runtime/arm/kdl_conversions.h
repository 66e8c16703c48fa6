#pragma once
// Conversions between kgrasp poses and orocos KDL types (internal to
// runtime/arm: KDL headers stay out of the public headers).

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "runtime/arm/arm_model.h"

namespace kg {

inline Pose ToPose(const KDL::Frame& f) {
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = f.M(r, c);
    X.translation()[r] = f.p[r];
  }
  return X;
}

inline KDL::Frame ToKdlFrame(const Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Vector3d& p = X.translation();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

// The chain base -> flange (7 revolute DH segments) -> tool (one fixed segment).
inline KDL::Chain MakeKdlChain(const ArmModel& m) {
  KDL::Chain chain;
  for (const DhRow& r : m.dh) {
    // KDL::Frame::DH is RotZ(theta) TransZ(d) TransX(a) RotX(alpha), the
    // segment's tip after its joint: the theta offset goes in front.
    const KDL::Frame offset = KDL::Frame(KDL::Rotation::RotZ(r.theta_offset));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  offset * KDL::Frame::DH(r.a, r.alpha, r.d, 0.0)));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), ToKdlFrame(m.X_FT)));
  return chain;
}

}  // namespace kg
