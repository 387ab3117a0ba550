// Princeton Segmentation Benchmark: scoring segmentations against the human ones.
//
// - Human mode: for each model, every human segmentation is scored against every other human
//   segmentation of that model (all ordered pairs i != j; the benchmark's groupSegEval "leave one
//   out" scheme), the scores are averaged per model, then over the models of a category and over
//   all models (report.h).
// - Method mode: one segmentation per model, scored against every human segmentation of the
//   model, averaged per model.
//
// Standard library only (std::thread for the optional parallel loop over models).
#ifndef LCCH_PSB_EVALUATE_H
#define LCCH_PSB_EVALUATE_H

#include "psb/dataset.h"
#include "psb/mesh.h"
#include "psb/metrics.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace psb {

/// Scores of one model, averaged over its comparisons.
struct ModelScores {
  int model = 0;
  std::string category;
  std::optional<double> cd;  ///< mean over the comparisons that have a CD value; none if none has
  double rm = 0, rf = 0, hd = 0, gce = 0, lce = 0, ri = 0;
  /// Method mode: segments of the evaluated segmentation; human mode: mean over the humans.
  double num_segments = 0;
  std::size_t comparisons = 0;     ///< pairs scored (0: the model has no score)
  std::size_t cd_comparisons = 0;  ///< of which with a CD value
};

/// Running mean of Scores.
class ScoreMean {
public:
  void add(const Scores& s) {
    ++n_;
    if (s.cd) {
      cd_ += *s.cd;
      ++ncd_;
    }
    rm_ += s.rm;
    rf_ += s.rf;
    hd_ += s.hd;
    gce_ += s.gce;
    lce_ += s.lce;
    ri_ += s.ri;
  }
  /// Fills the metric fields and counts of `out` (model, category, num_segments untouched).
  void finish(ModelScores& out) const {
    out.comparisons = n_;
    out.cd_comparisons = ncd_;
    out.cd = ncd_ ? std::optional<double>(cd_ / static_cast<double>(ncd_)) : std::nullopt;
    const double n = n_ ? static_cast<double>(n_) : 1.0;
    out.rm = rm_ / n;
    out.rf = rf_ / n;
    out.hd = hd_ / n;
    out.gce = gce_ / n;
    out.lce = lce_ / n;
    out.ri = ri_ / n;
  }

private:
  std::size_t n_ = 0, ncd_ = 0;
  double cd_ = 0, rm_ = 0, rf_ = 0, hd_ = 0, gce_ = 0, lce_ = 0, ri_ = 0;
};

/// One model of the benchmark, loaded and prepared.
struct ModelData {
  int model = 0;
  std::string category;
  Mesh mesh;
  MeshContext context;
  std::vector<std::string> human_files;
  std::vector<Segmentation> humans;
};

/// Reads <data_dir>/off/<N>.off and all <data_dir>/seg/<N>/<N>_<k>.seg; throws
/// std::runtime_error when the mesh or a segmentation cannot be read or does not fit.
inline ModelData load_model(const std::string& data_dir, int model) {
  ModelData d;
  d.model = model;
  d.category = category_of(model);
  d.mesh = read_off(off_path(data_dir, model));
  d.context.build(d.mesh);
  d.human_files = human_seg_files(data_dir, model);
  d.humans.reserve(d.human_files.size());
  for (const auto& f : d.human_files) d.humans.push_back(prepare(d.context, read_seg(f, d.context.num_faces)));
  return d;
}

/// The same from the folder of `folders` that holds the model.
inline ModelData load_model(const Data_folders& folders, int model) {
  return load_model(folders.folder_of(model), model);
}

/// Human mode on one model: every human segmentation against every other one.
inline ModelScores score_humans(const MeshContext& ctx, const std::vector<Segmentation>& humans) {
  ModelScores out;
  ScoreMean mean;
  for (std::size_t i = 0; i < humans.size(); ++i)
    for (std::size_t j = 0; j < humans.size(); ++j)
      if (i != j) mean.add(compare(ctx, humans[i], humans[j]));
  mean.finish(out);
  double k = 0;
  for (const auto& h : humans) k += h.num_segments;
  out.num_segments = humans.empty() ? 0 : k / static_cast<double>(humans.size());
  return out;
}

inline ModelScores score_humans(const ModelData& d) {
  ModelScores out = score_humans(d.context, d.humans);
  out.model = d.model;
  out.category = d.category;
  return out;
}

/// Method mode on one model: `s` against every human segmentation.
inline ModelScores score_against_humans(const MeshContext& ctx, const Segmentation& s,
                                        const std::vector<Segmentation>& humans) {
  ModelScores out;
  ScoreMean mean;
  for (const auto& h : humans) mean.add(compare(ctx, s, h));
  mean.finish(out);
  out.num_segments = s.num_segments;
  return out;
}

inline ModelScores score_against_humans(const ModelData& d, const std::vector<int>& labels) {
  ModelScores out = score_against_humans(d.context, prepare(d.context, labels), d.humans);
  out.model = d.model;
  out.category = d.category;
  return out;
}

/// A model scored on some of its faces only (psb_benchmark --corrupt onesided: the faces that
/// kept a sample). The metrics are the benchmark's on the mesh made of those faces: areas, face
/// pairs and face counts over them, cuts on the edges between two of them, CD's distances along
/// their edges and over their average radius. A submesh rather than a mask inside metrics.h, so
/// that the scores are those of the code checked against the benchmark's human table.
struct Face_subset {
  std::vector<int> faces;  ///< the model's faces kept, increasing
  MeshContext context;     ///< of the mesh of those faces (vertices renumbered)
  std::vector<Segmentation> humans;  ///< the human segmentations on those faces

  /// Per-face labels of the whole mesh restricted to the kept faces.
  std::vector<int> restrict(const std::vector<int>& labels) const {
    std::vector<int> out(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) out[k] = labels[static_cast<std::size_t>(faces[k])];
    return out;
  }
};

/// The faces f of `d` with keep[f]. Throws std::invalid_argument when `keep` does not have one
/// entry per face or keeps none.
inline Face_subset face_subset(const ModelData& d, const std::vector<char>& keep) {
  if (keep.size() != d.mesh.faces.size())
    throw std::invalid_argument("psb::face_subset: " + std::to_string(keep.size()) + " flags for " +
                                std::to_string(d.mesh.faces.size()) + " faces");
  Face_subset s;
  Mesh sub;
  std::vector<int> vertex(d.mesh.vertices.size(), -1);
  for (std::size_t f = 0; f < keep.size(); ++f) {
    if (!keep[f]) continue;
    s.faces.push_back(static_cast<int>(f));
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      int& v = vertex[static_cast<std::size_t>(d.mesh.faces[f][k])];
      if (v < 0) {
        v = static_cast<int>(sub.vertices.size());
        sub.vertices.push_back(d.mesh.vertices[static_cast<std::size_t>(d.mesh.faces[f][k])]);
      }
      face[k] = v;
    }
    sub.faces.push_back(face);
  }
  if (s.faces.empty()) throw std::invalid_argument("psb::face_subset: no face kept");
  s.context.build(sub);
  for (const Segmentation& h : d.humans) s.humans.push_back(prepare(s.context, s.restrict(h.labels)));
  return s;
}

/// Method mode on the faces of `s`: `labels` (one per face of the whole mesh) against every
/// human segmentation, on those faces.
inline ModelScores score_against_humans(const ModelData& d, const Face_subset& s, const std::vector<int>& labels) {
  ModelScores out = score_against_humans(s.context, prepare(s.context, s.restrict(labels)), s.humans);
  out.model = d.model;
  out.category = d.category;
  return out;
}

/// Human mode on the faces of `s`.
inline ModelScores score_humans(const ModelData& d, const Face_subset& s) {
  ModelScores out = score_humans(s.context, s.humans);
  out.model = d.model;
  out.category = d.category;
  return out;
}

/// Runs `fn(model)` for every model on `threads` threads (0: hardware concurrency); returns the
/// results in the order of `models`. The first exception thrown is rethrown after all threads stop.
template <class Fn>
auto for_each_model(const std::vector<int>& models, Fn fn, unsigned threads = 1)
    -> std::vector<decltype(fn(0))> {
  std::vector<decltype(fn(0))> out(models.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, models.size())));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&]() {
    for (;;) {
      const std::size_t i = next++;
      if (i >= models.size()) return;
      try {
        out[i] = fn(models[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = models.size();
        return;
      }
    }
  };
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  return out;
}

/// Human mode over a set of models of the data folder.
inline std::vector<ModelScores> score_humans(const std::string& data_dir, const std::vector<int>& models,
                                             unsigned threads = 1) {
  return for_each_model(models, [&](int id) { return score_humans(load_model(data_dir, id)); }, threads);
}

}  // namespace psb

#endif  // LCCH_PSB_EVALUATE_H
