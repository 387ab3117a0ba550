// Princeton Segmentation Benchmark runner: a benchmark mesh as a CGAL::Surface_mesh, for the
// methods that segment the mesh itself (lcch's segment_mesh() and the peer cgal_sdf), and their
// face labels back in the OFF file's face order.
//
// The faces are added in OFF order. A face that Surface_mesh refuses (a non-manifold
// configuration) gets the label of the accepted face whose centroid is nearest, so every face of
// the file is scored.
#ifndef LCCH_PSB_SURFACE_MESH_H
#define LCCH_PSB_SURFACE_MESH_H

#include "psb/label_transfer.h"
#include "psb/mesh.h"

#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

/// A benchmark mesh as a Surface_mesh, and per OFF face its face there (null if refused).
template <typename Point_3>
struct Psb_surface_mesh {
  using Surface_mesh = CGAL::Surface_mesh<Point_3>;
  using Face = typename Surface_mesh::Face_index;
  Surface_mesh mesh;
  std::vector<Face> faces;
};

/// `mesh` as a Surface_mesh with `Point_3` positions; `method` names the caller in the error
/// thrown when no face can be added.
template <typename Point_3>
Psb_surface_mesh<Point_3> to_surface_mesh(const Mesh& mesh, const std::string& method) {
  Psb_surface_mesh<Point_3> out;
  using Vertex = typename Psb_surface_mesh<Point_3>::Surface_mesh::Vertex_index;
  std::vector<Vertex> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vertices.push_back(out.mesh.add_vertex(Point_3(v[0], v[1], v[2])));
  out.faces.resize(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    out.faces[f] = out.mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
  }
  if (out.mesh.number_of_faces() == 0)
    throw std::runtime_error(method + ": no face could be added to the Surface_mesh");
  return out;
}

/// The labels of `segment` (a property map of the Surface_mesh's faces) per face of `mesh`, in
/// OFF order; refused faces take the label of the nearest accepted face.
template <typename Point_3, typename SegmentMap>
std::vector<int> off_face_labels(const Mesh& mesh, const Psb_surface_mesh<Point_3>& sm, const SegmentMap& segment) {
  std::vector<int> labels(mesh.faces.size(), -1);
  for (std::size_t f = 0; f < sm.faces.size(); ++f)
    if (sm.faces[f] != Psb_surface_mesh<Point_3>::Surface_mesh::null_face())
      labels[f] = static_cast<int>(get(segment, sm.faces[f]));
  if (sm.mesh.number_of_faces() < mesh.faces.size()) fill_unlabelled(face_centroids(mesh), labels);
  return labels;
}

}  // namespace psb

#endif  // LCCH_PSB_SURFACE_MESH_H
