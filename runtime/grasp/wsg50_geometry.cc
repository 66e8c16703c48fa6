#include "runtime/grasp/wsg50_geometry.h"

#include "runtime/common/error.h"

namespace kg {

bool Wsg50Geometry::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(max_opening > 0.0)) return fail("max_opening must be positive");
  if (!(finger_length > 0.0)) return fail("finger_length must be positive");
  if (!(finger_width > 0.0)) return fail("finger_width must be positive");
  if (!(finger_thickness > 0.0)) return fail("finger_thickness must be positive");
  if (!(pad_length > 0.0) || pad_length > finger_length)
    return fail("pad_length must be in (0, finger_length]");
  if (!(palm_size.minCoeff() > 0.0)) return fail("palm_size must be positive");
  if (max_opening + 2.0 * finger_thickness > palm_size.x()) {
    return fail("palm_size.x must hold both fingers at max_opening");
  }
  if (!(max_force > 0.0) || !(mass > 0.0)) return fail("max_force and mass must be positive");
  return true;
}

OrientedBox Wsg50Geometry::PalmBox(double sweep) const {
  KG_CHECK_ARG(sweep >= 0.0, "sweep must be >= 0, got ", sweep);
  const double z_top = palm_face_z();
  const double z_bottom = z_top - palm_size.z() - sweep;
  OrientedBox box;
  box.half_extents =
      Eigen::Vector3d(0.5 * palm_size.x(), 0.5 * palm_size.y(), 0.5 * (z_top - z_bottom));
  box.X_FB = Translation(Eigen::Vector3d(0.0, 0.0, 0.5 * (z_top + z_bottom)));
  return box;
}

OrientedBox Wsg50Geometry::FingerBox(Finger f, double opening, double sweep) const {
  KG_CHECK_ARG(opening >= 0.0 && opening <= max_opening, "opening must be in [0, ", max_opening,
               "] m, got ", opening);
  KG_CHECK_ARG(sweep >= 0.0, "sweep must be >= 0, got ", sweep);
  const double x_pad = PadFaceX(f, opening);
  const double x_centre = x_pad + (f == Finger::kA ? -0.5 : 0.5) * finger_thickness;
  const double z_top = tip_z();
  const double z_bottom = palm_face_z() - sweep;
  OrientedBox box;
  box.half_extents =
      Eigen::Vector3d(0.5 * finger_thickness, 0.5 * finger_width, 0.5 * (z_top - z_bottom));
  box.X_FB = Translation(Eigen::Vector3d(x_centre, 0.0, 0.5 * (z_top + z_bottom)));
  return box;
}

Pose Wsg50Geometry::X_GF() const {
  return Translation(Eigen::Vector3d(0.0, 0.0, palm_face_z() - palm_size.z()));
}

}  // namespace kg
