#pragma once
// Writes a PpfModel into the "ppf" section of a bundle, in the layout
// runtime/ppf/ppf_model_io.h documents and ReadPpfModel reads back.

#include "runtime/bundle/h5.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

// `section` is the (empty) group from BundleWriter::CreateSection("ppf").
void WritePpfModel(h5::Group& section, const PpfModel& model);

}  // namespace kg
