#pragma once
// Open-set recognition: does perception name the objects it has models of
// and answer "unknown" for the others? Scenes as in `kgrasp bench ppf`
// (bench_scene.h): one object at a random pose on the table, the simulated
// Xtion, segmentation, a random cut. The objects are the known ones (their
// models given) and procedural variants the models do not know
// (models/kitchenware_variants.h). Each cluster goes through the runtime's
// decision (runtime/perception/cluster_interpretation.h) with every model;
// the record keeps the best candidate's verification score, so the rates
// follow for any threshold: the ROC-like table that calibrates
// InterpretationOptions::min_score (`kgrasp bench openset`).

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/ppf/bench_objects.h"
#include "runtime/perception/cluster_interpretation.h"
#include "runtime/ppf/detector.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

struct OpenSetOptions {
  int scenes_per_object = 10;
  double noise_level = 1.0;    // x the Xtion noise model
  double max_occlusion = 0.3;  // cut fraction drawn from [0, max_occlusion]
  std::uint32_t seed = 1;
  DetectorOptions detector;              // overlap suppression is turned off
  InterpretationOptions interpretation;  // its min_score is the operating point
  bool IsValid(std::string* error) const;
};

struct OpenSetTrial {
  std::string object;         // the object in the scene
  bool known = false;         // a model of it was given
  bool segmented = false;     // segmentation separated it
  std::string candidate;      // best candidate's model ("" when no pose was proposed)
  double score = 0;           // its verification score
  bool pose_correct = false;  // the candidate is the object and its pose passes bench ppf's test
  SceneFit fit;               // the candidate's verification (its figures and gates)
  double tilt = 0;            // radians, its z axis against the table normal
  bool snapped = false;       // it stood and was snapped onto the table
};

struct OpenSetRates {
  double threshold = 0;
  int known = 0, unknown = 0;       // segmented trials of each kind
  double known_correct_rate = 0;    // known objects named right at a correct pose
  double unknown_correct_rate = 0;  // unknown objects answered "unknown"
  double wrong_name_rate = 0;       // trials named as another object, of all trials
  double known_rejected_rate = 0;   // known objects answered "unknown"
};

struct OpenSetResult {
  OpenSetOptions options;
  std::vector<OpenSetTrial> trials;
  double seconds = 0;
};

// Runs every object of `known` (with `models`, matched by name) and of
// KitchenwareVariantNames(). Throws kg::ArgumentError for invalid options,
// no models, or a known object without a model.
OpenSetResult RunOpenSet(const std::vector<std::shared_ptr<const PpfModel>>& models,
                         const std::vector<BenchObject>& known, const OpenSetOptions& options,
                         const std::function<void(const std::string&)>& progress = nullptr);

// The rates when candidates scoring at least `threshold` are named.
OpenSetRates RatesAt(const OpenSetResult& result, double threshold);

// Options, the rates at the operating point, a table of rates from 0 to 1
// in steps of 0.05 (`roc`), and every trial.
nlohmann::json OpenSetJson(const OpenSetResult& result);

// The figure: rates against the threshold, and the scores of known and
// unknown objects. Throws kg::InputError naming the file.
void SaveOpenSetFigure(const OpenSetResult& result, const std::string& png_path);

// Human-readable lines: the operating point, the ROC table, the per-object
// share answered unknown or named right.
std::vector<std::string> OpenSetReport(const OpenSetResult& result);

}  // namespace kg
