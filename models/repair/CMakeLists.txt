# kg::mesh_repair -- closes users' meshes with CGAL's Polygon Mesh Processing
# (soup repair, orientation, non-manifold splitting, hole filling) and, where
# that cannot close the surface, CGAL's 3D alpha wrapping. CGAL is header-only
# and slow to compile: it stays in mesh_repair.cc, behind the project's own
# TriangleMesh in mesh_repair.h.
kg_add_library(NAME mesh_repair
  SOURCES mesh_repair.cc
  PUBLIC_DEPS kg::geometry Eigen3::Eigen
  PRIVATE_DEPS kg::common CGAL::CGAL)
