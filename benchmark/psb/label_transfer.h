// Princeton Segmentation Benchmark runner: labels of sampled points back to the mesh faces.
//
// - A face takes the majority label of its samples, ties going to the smallest label.
// - A face without samples takes the label of the sample nearest to its centroid.
//   Both are segment_mesh()'s transfer (CGAL/LCCH_segmentation/internal/mesh_sampling.h).
// - fill_unlabelled() gives points a method left unlabelled (negative label, e.g. the points PCL
//   drops) the label of the nearest labelled point.
// - transfer_surface_labels_to_faces() leaves out the samples without a face (stray points).
#ifndef LCCH_PSB_LABEL_TRANSFER_H
#define LCCH_PSB_LABEL_TRANSFER_H

#include "psb/mesh.h"
#include "psb/sampling.h"

#include <CGAL/LCCH_segmentation/internal/mesh_sampling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

/// Nearest-point queries over a fixed set of points (a CGAL kd-tree over their indices).
class Nearest_point_index {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = Kernel::Point_3;
  using Point_map = CGAL::Pointer_property_map<Point_3>::type;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, CGAL::Search_traits_3<Kernel>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;
  using Distance = Search::Distance;

public:
  /// Indexes the points `points[i]` for the i in `subset` (all points when `subset` is null).
  explicit Nearest_point_index(const std::vector<Point3>& points, const std::vector<std::size_t>* subset = nullptr)
      : cgal_points_(points.size()) {
    for (std::size_t i = 0; i < points.size(); ++i) cgal_points_[i] = Point_3(points[i][0], points[i][1], points[i][2]);
    std::vector<std::size_t> ids;
    if (subset) {
      ids = *subset;
    } else {
      ids.resize(points.size());
      for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    }
    map_ = CGAL::make_property_map(cgal_points_);
    tree_ = std::make_unique<Tree>(ids.begin(), ids.end(), Tree::Splitter(), Traits(map_));
    tree_->build();
    empty_ = ids.empty();
  }

  bool empty() const { return empty_; }

  /// Index of the indexed point nearest to q. Precondition: !empty().
  std::size_t nearest(const Point3& q) const {
    if (empty_) throw std::logic_error("psb::Nearest_point_index::nearest: no point indexed");
    Search search(*tree_, Point_3(q[0], q[1], q[2]), 1, 0, true, Distance(map_));
    return search.begin()->first;
  }

private:
  std::vector<Point_3> cgal_points_;
  Point_map map_;
  std::unique_ptr<Tree> tree_;
  bool empty_ = true;
};

/// Gives every point with a negative label the label of the nearest point with a non-negative
/// one. Returns the number of points relabelled. Throws std::invalid_argument when no point is
/// labelled (and some is not) or the sizes differ.
inline std::size_t fill_unlabelled(const std::vector<Point3>& points, std::vector<int>& labels) {
  if (labels.size() != points.size())
    throw std::invalid_argument("psb::fill_unlabelled: " + std::to_string(labels.size()) + " labels for " +
                                std::to_string(points.size()) + " points");
  std::vector<std::size_t> labelled, unlabelled;
  for (std::size_t i = 0; i < labels.size(); ++i) (labels[i] >= 0 ? labelled : unlabelled).push_back(i);
  if (unlabelled.empty()) return 0;
  if (labelled.empty()) throw std::invalid_argument("psb::fill_unlabelled: no point has a label");
  const Nearest_point_index index(points, &labelled);
  std::vector<int> filled(unlabelled.size());
  for (std::size_t k = 0; k < unlabelled.size(); ++k) filled[k] = labels[index.nearest(points[unlabelled[k]])];
  for (std::size_t k = 0; k < unlabelled.size(); ++k) labels[unlabelled[k]] = filled[k];
  return unlabelled.size();
}

/// Per-face labels from per-sample labels (all non-negative): the majority label of a face's
/// samples, ties to the smallest label; a face without samples takes the label of the sample
/// nearest to its centroid. `faces_without_samples`, when given, receives their number.
inline std::vector<int> transfer_labels_to_faces(const Mesh& mesh, const Samples& samples, const std::vector<int>& labels,
                                                 std::size_t* faces_without_samples = nullptr) {
  if (labels.size() != samples.size())
    throw std::invalid_argument("psb::transfer_labels_to_faces: " + std::to_string(labels.size()) +
                                " labels for " + std::to_string(samples.size()) + " samples");
  namespace LI = CGAL::LCCH_segmentation::internal;
  const std::size_t F = mesh.faces.size();
  LI::Mesh_samples package_samples;
  package_samples.points.reserve(samples.size());
  package_samples.faces.reserve(samples.size());
  std::vector<std::size_t> package_labels(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int f = samples.faces[i];
    if (f < 0 || static_cast<std::size_t>(f) >= F)
      throw std::invalid_argument("psb::transfer_labels_to_faces: sample " + std::to_string(i) + " on face " +
                                  std::to_string(f) + ", the mesh has " + std::to_string(F) + " faces");
    if (labels[i] < 0)
      throw std::invalid_argument("psb::transfer_labels_to_faces: sample " + std::to_string(i) +
                                  " has no label (" + std::to_string(labels[i]) + ")");
    const Point3& p = samples.points[i];
    package_samples.points.emplace_back(p[0], p[1], p[2]);
    package_samples.faces.push_back(static_cast<std::size_t>(f));
    package_labels[i] = static_cast<std::size_t>(labels[i]);
  }
  std::vector<int> face_samples(F, 0);
  for (int f : samples.faces) face_samples[static_cast<std::size_t>(f)] = 1;
  const std::size_t empty = static_cast<std::size_t>(std::count(face_samples.begin(), face_samples.end(), 0));
  if (faces_without_samples) *faces_without_samples = empty;
  if (empty > 0 && samples.size() == 0) throw std::invalid_argument("psb::transfer_labels_to_faces: no samples");
  // The transfer of segment_mesh(): the majority of a face's samples, else the sample nearest
  // to its centroid.
  const std::vector<std::size_t> face_labels = LI::face_labels_from_samples<CGAL::Sequential_tag>(
      mesh_triangles(mesh), package_samples, package_labels);
  return std::vector<int>(face_labels.begin(), face_labels.end());
}

/// transfer_labels_to_faces() for samples some of which have no face (face -1: the stray points
/// of psb_benchmark --corrupt stray): those take no part, neither in a face's vote nor as the
/// sample nearest to the centroid of a face without samples. Throws std::invalid_argument when
/// no sample has a face.
inline std::vector<int> transfer_surface_labels_to_faces(const Mesh& mesh, const Samples& samples,
                                                         const std::vector<int>& labels) {
  if (labels.size() != samples.size())
    throw std::invalid_argument("psb::transfer_surface_labels_to_faces: " + std::to_string(labels.size()) +
                                " labels for " + std::to_string(samples.size()) + " samples");
  Samples surface;
  std::vector<int> surface_labels;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples.faces[i] != -1) {
      surface.points.push_back(samples.points[i]);
      surface.faces.push_back(samples.faces[i]);
      surface_labels.push_back(labels[i]);
    }
  if (surface.size() == 0) throw std::invalid_argument("psb::transfer_surface_labels_to_faces: no sample on the surface");
  return transfer_labels_to_faces(mesh, surface, surface_labels);
}

}  // namespace psb

#endif  // LCCH_PSB_LABEL_TRANSFER_H
