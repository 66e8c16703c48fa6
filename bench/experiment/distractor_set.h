#pragma once
// The unknown objects of the mixed-scene experiment: the procedural variants
// of the shipped kitchenware (models/kitchenware_variants.h) that the
// pipeline's model library holds no model of, as scene objects (mesh and
// convex pieces, for the camera and physics), and the draw of a few of them
// for one episode. They stand beside the target; the pipeline must never
// grasp one as a known object.

#include <random>
#include <vector>

#include "runtime/pipeline/model_library.h"
#include "sim/scene/scene.h"

namespace kg {

class DistractorSet {
 public:
  // The variants `library` has no model of (by name). Throws
  // kg::ArgumentError when it holds every one.
  explicit DistractorSet(const ModelLibrary& library);

  // `count` distinct distractors drawn with `rng`, in the order drawn
  // (X_WO identity: the scene generator places them). Throws
  // kg::ArgumentError for a count outside [0, size()].
  std::vector<SceneObject> Draw(int count, std::mt19937& rng) const;

  int size() const { return static_cast<int>(objects_.size()); }
  const std::vector<SceneObject>& objects() const { return objects_; }

 private:
  std::vector<SceneObject> objects_;
};

}  // namespace kg
