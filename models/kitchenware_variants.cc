#include "models/kitchenware_variants.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/common/error.h"
#include "runtime/common/hash.h"

namespace kg {
namespace {

struct VariantSpec {
  const char* name;
  const char* source;
  double s_xy, s_z;
  const char* what;
};

const std::vector<VariantSpec>& Specs() {
  static const std::vector<VariantSpec> specs = {
      {"jar", "soda_can", 1.4, 0.9, "jar (a soda can 1.4x wider, 0.9x as tall)"},
      {"tall_tin", "soda_can", 0.8, 1.6, "tall tin (a soda can 0.8x as wide, 1.6x taller)"},
      {"pot", "bowl", 0.75, 2.2, "pot (a bowl 0.75x as wide, 2.2x taller)"},
      {"wide_tumbler", "tapered_cup", 1.4, 0.7,
       "wide tumbler (a tapered cup 1.4x wider, 0.7x as tall)"},
      {"big_mug", "mug", 1.45, 1.45, "big mug (the mug 1.45x in every direction)"},
      {"flute", "wine_glass", 0.6, 1.3, "flute (a wine glass 0.6x as wide, 1.3x taller)"},
  };
  return specs;
}

void Scale(const Eigen::Vector3d& s, TriangleMesh* mesh) {
  mesh->vertices = s.asDiagonal() * mesh->vertices;
}

}  // namespace

std::vector<std::string> KitchenwareVariantNames() {
  std::vector<std::string> names;
  for (const VariantSpec& v : Specs()) names.emplace_back(v.name);
  return names;
}

KitchenObject MakeKitchenwareVariant(const std::string& name) {
  for (const VariantSpec& v : Specs()) {
    if (name != v.name) continue;
    KitchenObject obj = MakeKitchenObject(v.source);
    const Eigen::Vector3d s(v.s_xy, v.s_xy, v.s_z);
    Scale(s, &obj.mesh);
    for (TriangleMesh& piece : obj.convex_pieces) Scale(s, &piece);
    for (Eigen::Vector3d& p : obj.cavity_probes) p = s.asDiagonal() * p;
    obj.name = v.name;
    obj.description = v.what;
    obj.analytic_volume *= v.s_xy * v.s_xy * v.s_z;
    obj.nominal_diameter *= v.s_xy;
    obj.height *= v.s_z;
    nlohmann::json spec = nlohmann::json::parse(obj.spec_json);
    spec["variant_of"] = v.source;
    spec["scale_xy"] = v.s_xy;
    spec["scale_z"] = v.s_z;
    spec["object"] = obj.name;
    obj.spec_json = spec.dump();
    obj.spec_hash = ToHex64(Fnv1a64(obj.spec_json));
    return obj;
  }
  std::ostringstream valid;
  for (const VariantSpec& v : Specs()) valid << (valid.tellp() ? ", " : "") << v.name;
  throw ArgumentError("unknown kitchenware variant '" + name + "' (expected one of " + valid.str() +
                      ")");
}

}  // namespace kg
