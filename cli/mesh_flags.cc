#include "cli/mesh_flags.h"

#include "models/mesh_preparation.h"

namespace kg::cli {

void MeshFlags::Add(CLI::App& app) {
  app.add_option("--units", units,
                 "unit of the file's coordinates: m, mm, cm, in, or auto (guessed from the size, "
                 "the guess printed)")
      ->check(CLI::IsMember({"m", "mm", "cm", "in", "auto"}))
      ->capture_default_str();
  app.add_option("--scale", scale, "metres per file unit (overrides --units)")
      ->check(CLI::PositiveNumber);
  app.add_option("--up", up,
                 "file axis pointing up when the object rests on a table: x, y, z, -x, -y, -z, or "
                 "auto (the axis of revolution, the opening up)")
      ->check(CLI::IsMember({"x", "y", "z", "-x", "-y", "-z", "auto"}))
      ->capture_default_str();
  app.add_option("--symmetry", symmetry,
                 "z (symmetric about the axis of revolution), none, or auto (detected)")
      ->check(CLI::IsMember({"z", "none", "auto"}))
      ->capture_default_str();
  app.add_flag("--no-wrap", no_wrap,
               "refuse a mesh the repair cannot close instead of replacing it by its watertight "
               "wrap");
}

MeshPreparationOptions MeshFlags::ToOptions() const {
  MeshPreparationOptions o;
  if (units != "auto") o.units = ParseMeshUnits(units);
  o.scale = scale;
  o.up_F = ParseUpAxis(up);
  if (symmetry != "auto") o.symmetry = ParseSymmetry(symmetry);
  o.repair.allow_wrap = !no_wrap;
  return o;
}

}  // namespace kg::cli
