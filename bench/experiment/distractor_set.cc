#include "bench/experiment/distractor_set.h"

#include <algorithm>
#include <numeric>

#include "models/kitchenware_variants.h"
#include "runtime/common/error.h"

namespace kg {

DistractorSet::DistractorSet(const ModelLibrary& library) {
  for (const std::string& name : KitchenwareVariantNames()) {
    if (library.Find(name) >= 0) continue;
    const KitchenObject k = MakeKitchenwareVariant(name);
    SceneObject o;
    o.name = name;
    o.geometry = k.collision();
    o.symmetry = k.symmetry;
    objects_.push_back(std::move(o));
  }
  KG_CHECK_ARG(!objects_.empty(),
               "DistractorSet: the model library knows every kitchenware variant; no object is "
               "unknown to it");
}

std::vector<SceneObject> DistractorSet::Draw(int count, std::mt19937& rng) const {
  KG_CHECK_ARG(count >= 0 && count <= size(), "distractors: ", count, " asked, ", size(),
               " unknown objects available");
  std::vector<int> order(objects_.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<SceneObject> out;
  for (int k = 0; k < count; ++k) {
    const int pick = std::uniform_int_distribution<int>(k, size() - 1)(rng);
    std::swap(order[k], order[pick]);
    out.push_back(objects_[order[k]]);
  }
  return out;
}

}  // namespace kg
