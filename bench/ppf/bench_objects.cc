#include "bench/ppf/bench_objects.h"

#include "models/kitchenware.h"

namespace kg {

TriangleMesh MakeLBlock() {
  // Counter-clockwise outline (seen from +z), shifted to centre the footprint.
  const double outline[6][2] = {{0, 0},       {0.12, 0},    {0.12, 0.04},
                                {0.04, 0.04}, {0.04, 0.09}, {0, 0.09}};
  const double cx = 0.045, cy = 0.03, height = 0.075;
  TriangleMesh m;
  m.vertices.resize(3, 12);
  for (int i = 0; i < 6; ++i) {
    m.vertices.col(i) << outline[i][0] - cx, outline[i][1] - cy, 0.0;
    m.vertices.col(6 + i) << outline[i][0] - cx, outline[i][1] - cy, height;
  }
  m.faces.resize(3, 20);
  int f = 0;
  // Caps: a fan from the reflex corner 3 covers the L exactly.
  const int fan[4][2] = {{4, 5}, {5, 0}, {0, 1}, {1, 2}};
  for (const auto& e : fan) {
    m.faces.col(f++) << 6 + 3, 6 + e[0], 6 + e[1];  // top, counter-clockwise from +z
    m.faces.col(f++) << 3, e[1], e[0];              // bottom, reversed
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.faces.col(f++) << i, j, 6 + j;
    m.faces.col(f++) << i, 6 + j, 6 + i;
  }
  return m;
}

std::vector<BenchObject> BenchObjects() {
  std::vector<BenchObject> out;
  for (const std::string& name : KitchenwareNames()) {
    KitchenObject k = MakeKitchenObject(name);
    out.push_back(BenchObject{name, std::move(k.mesh), k.symmetry});
  }
  out.push_back(BenchObject{"l_block", MakeLBlock(), Symmetry::kNone});
  return out;
}

}  // namespace kg
