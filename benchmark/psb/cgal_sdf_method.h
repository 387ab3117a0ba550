// Princeton Segmentation Benchmark runner: the peer "cgal_sdf", CGAL's Surface_mesh_segmentation
// (Shapira et al.'s Shape Diameter Function, then soft clustering and a graph cut) on the mesh.
//
// CGAL::sdf_values() then CGAL::segmentation_from_sdf_values() with CGAL's defaults: cone angle
// 2/3 pi, 25 rays, post-processing on; 5 clusters, smoothing lambda 0.26. The mesh is a
// CGAL::Surface_mesh built from the OFF faces in order. A face that Surface_mesh refuses (a
// non-manifold configuration) gets the label of the accepted face whose centroid is nearest.
#ifndef LCCH_PSB_CGAL_SDF_METHOD_H
#define LCCH_PSB_CGAL_SDF_METHOD_H

#include "psb/label_transfer.h"
#include "psb/mesh.h"
#include "psb/methods.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace psb {

struct Cgal_sdf_method : Mesh_method {
  std::size_t number_of_clusters = 5;  // CGAL's default
  double smoothing_lambda = 0.26;      // CGAL's default

  // A peer: timed as a whole.
  std::vector<int> segment(const Mesh& mesh, const Mesh_run&, Stage_times&) override {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Surface_mesh = CGAL::Surface_mesh<Kernel::Point_3>;
    using Face = Surface_mesh::Face_index;

    Surface_mesh sm;
    std::vector<Face> faces(mesh.faces.size());
    std::vector<Surface_mesh::Vertex_index> vertices;
    vertices.reserve(mesh.vertices.size());
    for (const auto& p : mesh.vertices) vertices.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      const auto& t = mesh.faces[f];
      faces[f] = sm.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    }
    if (sm.number_of_faces() == 0) throw std::runtime_error("cgal_sdf: no face could be added to the Surface_mesh");

    auto sdf = sm.add_property_map<Face, double>("f:sdf", 0.0).first;
    auto segment_ids = sm.add_property_map<Face, std::size_t>("f:segment", 0).first;
    CGAL::sdf_values(sm, sdf);
    CGAL::segmentation_from_sdf_values(sm, sdf, segment_ids, number_of_clusters, smoothing_lambda);

    std::vector<int> labels(mesh.faces.size(), -1);
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (faces[f] != Surface_mesh::null_face()) labels[f] = static_cast<int>(segment_ids[faces[f]]);
    if (sm.number_of_faces() < mesh.faces.size()) fill_unlabelled(face_centroids(mesh), labels);
    return labels;
  }
};

inline std::unique_ptr<Mesh_method> make_cgal_sdf_method() { return std::make_unique<Cgal_sdf_method>(); }

}  // namespace psb

#endif  // LCCH_PSB_CGAL_SDF_METHOD_H
