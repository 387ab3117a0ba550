// Princeton Segmentation Benchmark runner: the segmentation methods it compares.
//
// Two kinds of method:
// - Point_method: segments the point cloud sampled on the mesh (our method, the trivial
//   "one_segment" reference, PCL's LCCP and CPC); the runner takes the point labels back to the
//   faces (label_transfer.h).
// - Mesh_method: segments the mesh itself (CGAL's Surface_mesh_segmentation, "cgal_sdf"; our
//   method on the clean samples, through segment_mesh(), which samples the mesh as the runner
//   does).
// The runner makes one instance per model (so a method may keep state in its object without
// locking) and times the call; a method may also report its own stages in Stage_times.
//
// Standard library only, so that the PCL translation unit can include it without CGAL.
#ifndef LCCH_PSB_METHODS_H
#define LCCH_PSB_METHODS_H

#include "psb/mesh.h"

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace psb {

using Point_list = std::vector<std::array<double, 3>>;
/// --param key=value pairs of the command line, as given.
using Method_parameters = std::map<std::string, std::string>;

/// Wall-clock seconds of named stages, in the order of their first use; adding to a stage
/// again accumulates. The runner writes stage s as the CSV column time_s.
class Stage_times {
public:
  void add(const std::string& stage, double seconds) {
    for (auto& s : stages_)
      if (s.first == stage) {
        s.second += seconds;
        return;
      }
    stages_.emplace_back(stage, seconds);
  }

  /// Runs f() and adds its wall time to `stage`; returns what f returns.
  template <class F>
  auto time(const std::string& stage, F&& f) -> decltype(f()) {
    struct Guard {
      Stage_times& times;
      const std::string& stage;
      std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
      ~Guard() { times.add(stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()); }
    } guard{*this, stage};
    return f();
  }

  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }
  bool empty() const { return stages_.empty(); }
  double total() const {
    double t = 0;
    for (const auto& s : stages_) t += s.second;
    return t;
  }

private:
  std::vector<std::pair<std::string, double>> stages_;
};

/// A segmentation method over a point cloud.
struct Point_method {
  virtual ~Point_method() = default;

  /// One label per point of `points`; labels are any non-negative ids (the runner makes them
  /// contiguous), a negative label means "unlabelled" and the runner gives such a point the
  /// label of the nearest labelled point.
  /// \param normals  unit normals of the points (the normals of their faces) with
  ///                 --face-normals; otherwise null and the method estimates its own, unless
  ///                 needs_normals() asks the runner for estimated ones.
  /// \param params   the --param key=value pairs (given to the methods that take_parameters()).
  /// \param times    the method's own stages (optional; the runner times the whole call and
  ///                 records it as the stage "segment" when the method records none).
  virtual std::vector<int> segment(const Point_list& points, const Point_list* normals,
                                   const Method_parameters& params, Stage_times& times) = 0;

  /// True for a method that cannot estimate oriented normals itself: without --face-normals the
  /// runner then passes it normals from CGAL::LCCH_segmentation::estimate_normals() (the same
  /// estimate our method starts from), timed as its stage "normals".
  virtual bool needs_normals() const { return false; }

  /// True for a method that receives the --param pairs (our method); the peers run with one
  /// fixed parameter set and get an empty map.
  virtual bool takes_parameters() const { return false; }
};

/// What a mesh method gets besides the mesh: the run's sampling, for a method that samples the
/// mesh itself (our method, through segment_mesh()), and the --param pairs.
struct Mesh_run {
  std::size_t points = 0;            ///< --points
  std::uint64_t sampling_seed = 0;   ///< the seed of the runner's samples of this model
  Method_parameters params;          ///< the --param pairs, for the methods that take_parameters()
};

/// A segmentation method over the triangle mesh.
struct Mesh_method {
  virtual ~Mesh_method() = default;
  /// One non-negative label per face of `mesh`.
  virtual std::vector<int> segment(const Mesh& mesh, const Mesh_run& run, Stage_times& times) = 0;
  /// True for a method that receives the --param pairs (our method).
  virtual bool takes_parameters() const { return false; }
};

/// The trivial reference: the whole shape is one segment.
struct One_segment_method : Point_method {
  std::vector<int> segment(const Point_list& points, const Point_list*, const Method_parameters&,
                           Stage_times&) override {
    return std::vector<int>(points.size(), 0);
  }
};

}  // namespace psb

#endif  // LCCH_PSB_METHODS_H
