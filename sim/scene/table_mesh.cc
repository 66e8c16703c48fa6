#include "sim/scene/table_mesh.h"

#include "runtime/common/error.h"

namespace kg {

TriangleMesh TableMesh(const Table& table) {
  KG_CHECK_ARG(table.size.x() > 0 && table.size.y() > 0, "table.size must be positive, got ",
               table.size.transpose());
  KG_CHECK_ARG(table.thickness > 0, "table.thickness must be positive, got ", table.thickness);
  const Eigen::Vector3d lo(table.centre.x() - 0.5 * table.size.x(),
                           table.centre.y() - 0.5 * table.size.y(), table.height - table.thickness);
  const Eigen::Vector3d hi(table.centre.x() + 0.5 * table.size.x(),
                           table.centre.y() + 0.5 * table.size.y(), table.height);
  TriangleMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.col(i) << ((i & 1) ? hi.x() : lo.x()), ((i & 2) ? hi.y() : lo.y()),
        ((i & 4) ? hi.z() : lo.z());
  }
  // Corner i has bit 0 = +x, bit 1 = +y, bit 2 = +z; faces counter-clockwise from outside.
  mesh.faces.resize(3, 12);
  mesh.faces << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,            //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  return mesh;
}

}  // namespace kg
