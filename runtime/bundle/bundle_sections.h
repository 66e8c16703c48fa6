#pragma once
// The sections of a model bundle: top-level HDF5 groups beside /meta, each
// named once here. Every section has one reader and one writer,
//   T ReadXxx(const h5::Group& section);
//   void WriteXxx(h5::Group& section, const T& value);
// declared together in one runtime header with the section's layout:
//
//   section     holds              reader and writer
//   ppf         PpfModel           runtime/ppf/ppf_model_io.h
//   grasps      GraspSet           runtime/grasp/grasp_set_io.h
//   cds         CdsModel           runtime/dynamics/cds_model.h
//   collision   CollisionGeometry  runtime/bundle/mesh_section.h
//   seds        SedsModel          runtime/dynamics/seds_model.h
//
// An object's bundle (`kgrasp bundle build`) holds ppf, grasps, cds and
// collision; `kgrasp learn seds` writes a bundle with a seds section.

namespace kg {

inline constexpr const char* kPpfSection = "ppf";              // pose detection model
inline constexpr const char* kGraspSection = "grasps";         // grasp set, object frame
inline constexpr const char* kCdsSection = "cds";              // reach dynamics, grasp frame
inline constexpr const char* kCollisionSection = "collision";  // mesh and convex pieces
inline constexpr const char* kSedsSection = "seds";            // a single SEDS system

}  // namespace kg
