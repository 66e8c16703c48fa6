#pragma once
// The /ppf section of a model bundle (kPpfSection, bundle_sections.h): its
// writer and its reader. Format version 1, all matrices row-major (rows x cols):
//   @format_version int64  1
//   @name, @symmetry ("z" | "none"), @mode ("drost" | "symmetric")  strings
//   @diameter, @distance_step, @sampling_step, @refine_step, @d_th, @alpha_th
//                                  float64 (metres, rad)
//   @num_distance_bins, @num_angle_bins, @num_alpha_bins, @pairs_total  int64
//   @pairs_stored int64, @pairs_discarded_fraction float64 (both informative)
//   points, normals                (N x 3) float32, object frame, metres / unit
//   row_points, row_normals        (R x 3) float32, reference of each accumulator row
//   keys                           (K) int32, sorted unique
//   offsets                        (K + 1) int32
//   entries                        (E x 3) int32: row, quantised phi (0..65535), weight
//   refine_points, refine_normals  (M x 3) float32

#include "runtime/bundle/h5.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

inline constexpr std::int64_t kPpfFormatVersion = 1;

// Writes `model` into `section`, the (empty) group from
// BundleWriter::CreateSection(kPpfSection), in the layout above.
void WritePpfModel(h5::Group& section, const PpfModel& model);

// Reads the layout above.
// Throws kg::InputError naming the file, dataset and problem for a missing
// dataset or attribute, wrong shape or type, out-of-range values, or any
// inconsistency the PpfModel constructor rejects.
PpfModel ReadPpfModel(const h5::Group& section);

// ReadPpfModel in its two steps, for a loader that indexes one model on
// another thread while it reads the next file (the HDF5 reads stay on one
// thread): the section's contents, checked against the format; then the
// PpfModel constructor, its kg::ArgumentError rethrown as the kg::InputError
// ReadPpfModel throws, naming `where` (the section's h5::Group::Where()).
PpfModelData ReadPpfModelData(const h5::Group& section);
PpfModel IndexPpfModel(PpfModelData data, const std::string& where);

}  // namespace kg
