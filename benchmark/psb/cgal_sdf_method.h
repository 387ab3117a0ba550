// Princeton Segmentation Benchmark runner: the peer "cgal_sdf", CGAL's Surface_mesh_segmentation
// (Shapira et al.'s Shape Diameter Function, then soft clustering and a graph cut) on the mesh.
//
// CGAL::sdf_values() then CGAL::segmentation_from_sdf_values() with CGAL's defaults: cone angle
// 2/3 pi, 25 rays, post-processing on; 5 clusters, smoothing lambda 0.26. The mesh is a
// CGAL::Surface_mesh built from the OFF faces in order. A face that Surface_mesh refuses (a
// non-manifold configuration) gets the label of the accepted face whose centroid is nearest.
#ifndef LCCH_PSB_CGAL_SDF_METHOD_H
#define LCCH_PSB_CGAL_SDF_METHOD_H

#include "psb/mesh.h"
#include "psb/methods.h"
#include "psb/surface_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/mesh_segmentation.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace psb {

struct Cgal_sdf_method : Mesh_method {
  std::size_t number_of_clusters = 5;  // CGAL's default
  double smoothing_lambda = 0.26;      // CGAL's default

  // A peer: timed as a whole.
  std::vector<int> segment(const Mesh& mesh, const Mesh_run&, Stage_times&) override {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    auto sm = to_surface_mesh<Kernel::Point_3>(mesh, "cgal_sdf");
    using Face = Psb_surface_mesh<Kernel::Point_3>::Face;

    auto sdf = sm.mesh.add_property_map<Face, double>("f:sdf", 0.0).first;
    auto segment_ids = sm.mesh.add_property_map<Face, std::size_t>("f:segment", 0).first;
    CGAL::sdf_values(sm.mesh, sdf);
    CGAL::segmentation_from_sdf_values(sm.mesh, sdf, segment_ids, number_of_clusters, smoothing_lambda);

    return off_face_labels(mesh, sm, segment_ids);
  }
};

inline std::unique_ptr<Mesh_method> make_cgal_sdf_method() { return std::make_unique<Cgal_sdf_method>(); }

}  // namespace psb

#endif  // LCCH_PSB_CGAL_SDF_METHOD_H
