// What a CollisionGeometry is: an FCL OBBRSS hierarchy over one mesh (FCL only below src/), and
// which triangles share each vertex (the contact region's Fig. 7 test looks at a contact's
// neighbouring triangles).
#pragma once

#include <memory>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "graspsim/collision/collision_model.h"
#include "graspsim/geometry/triangle_mesh.h"

namespace graspsim::collision {

class CollisionGeometry {
 public:
  explicit CollisionGeometry(std::shared_ptr<const geometry::TriangleMesh> mesh);

  const geometry::TriangleMesh& mesh() const { return *mesh_; }
  const std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>& bvh() const { return bvh_; }

  /// The triangles (indices into mesh().triangles) that use a vertex. Meshes are welded when
  /// read, so these are all the triangles touching that point of the surface.
  struct TriangleRange {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };
  TriangleRange triangles_of_vertex(int vertex) const {
    const int* base = vertex_triangles_.data();
    return {base + vertex_triangle_offsets_[vertex], base + vertex_triangle_offsets_[vertex + 1]};
  }

 private:
  std::shared_ptr<const geometry::TriangleMesh> mesh_;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh_;
  // Compressed rows: vertex v's triangles are vertex_triangles_[offsets[v] .. offsets[v + 1]).
  std::vector<int> vertex_triangle_offsets_;
  std::vector<int> vertex_triangles_;
};

}  // namespace graspsim::collision
