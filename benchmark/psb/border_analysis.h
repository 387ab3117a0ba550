// Border analysis, for psb_borders: the borders between adjacent segments of a labelling,
// measured with stage 5's own measures (concave_splitting.h, weak_cut_merging.h) and a few of thickness and shape,
// and how well those measures tell the borders that most humans draw from those they do not.
//
// For a pair of adjacent segments A and B of n points, with W the summed stage-5 weight of the
// kNN edges between them and vol(A), vol(B) those of the edges within each (the weight is 1 on
// convex and planar relations and falls towards 0 on concave ones):
//   score       sqrt(n) (W / (vol(A) + W) + W / (vol(B) + W)), as merge_across_weak_cuts();
//   part score  the same with sqrt(m), m the points of the smaller segment;
//   mean weight W over the number of border edges;
//   SDF ratio   larger over smaller median shape diameter of the two, 1 when one has none (as
//               stage 5 takes them: most of its sampled points have no value);
//   linearity   1 - sqrt(l2 / l1) of each segment's points (l1 >= l2 the two largest eigenvalues
//               of their covariance): 0 for a disc or a ball, towards 1 for a rod;
//   alignment   |cos| of the angle between the two segments' principal axes.
#ifndef LCCH_PSB_BORDER_ANALYSIS_H
#define LCCH_PSB_BORDER_ANALYSIS_H

#include "psb/evaluate.h"
#include "psb/mesh.h"
#include "psb/sampling.h"

#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

/// One border between two adjacent segments `a < b`.
struct Border_pair {
  std::size_t a = 0, b = 0;
  double edges = 0.;          ///< kNN edges across the border (the entries of both directions, halved)
  std::size_t smaller = 0;    ///< points of the smaller segment
  double score = 0.;          ///< sqrt(n) times the normalized cut of the pair
  double part_score = 0.;     ///< sqrt(smaller) times the normalized cut
  double mean_weight = 0.;    ///< mean stage-5 weight of the border edges
  /// >= 1; 1 when a side has no median shape diameter (alike to any, as in stage 5); NaN without
  /// shape diameters
  double sdf_ratio = std::numeric_limits<double>::quiet_NaN();
  double linearity_smaller = 0., linearity_larger = 0.;
  double axis_alignment = 0.;
  double separated = std::numeric_limits<double>::quiet_NaN();  ///< share of the humans that separate a and b
};

namespace detail {

// Moments of a set of points: the centroid and the principal axis and eigenvalues.
struct Moments {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double count = 0.;
  void add(double x, double y, double z) {
    const Eigen::Vector3d v(x, y, z);
    sum += v;
    outer += v * v.transpose();
    count += 1.;
  }
  // 1 - sqrt(l2 / l1) and the principal axis; 0 and the x axis for fewer than 3 points.
  std::pair<double, Eigen::Vector3d> linearity() const {
    if (count < 3.) return {0., Eigen::Vector3d::UnitX()};
    const Eigen::Vector3d c = sum / count;
    const Eigen::Matrix3d cov = outer / count - c * c.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const double l1 = std::max(es.eigenvalues()[2], 0.), l2 = std::max(es.eigenvalues()[1], 0.);
    if (!(l1 > 0.)) return {0., es.eigenvectors().col(2)};
    return {1. - std::sqrt(l2 / l1), es.eigenvectors().col(2)};
  }
};

}  // namespace detail

/// The borders between adjacent segments of `labels` (one per point, any ids) with at least
/// `minimum_edges` kNN edges, in order of (a, b). `sdf` is empty or one value per point
/// (`CGAL::LCCH_segmentation::internal::is_shape_diameter()` marks the valid ones), computed with
/// `sdf_sample_stride` (`Sdf_options::sample_stride`).
inline std::vector<Border_pair> border_pairs(const std::vector<CGAL::LCCH_segmentation::internal::Point>& points,
                                             const CGAL::LCCH_segmentation::Neighborhood_graph& graph,
                                             const CGAL::LCCH_segmentation::Concave_convex_features& features,
                                             const std::vector<double>& sdf, const std::vector<std::size_t>& labels,
                                             const CGAL::LCCH_segmentation::Weak_cut_merging_options& options,
                                             std::size_t sdf_sample_stride, double minimum_edges = 10.) {
  namespace LI = CGAL::LCCH_segmentation::internal;
  const std::size_t n = points.size();
  if (graph.number_of_points() != n || labels.size() != n || (!sdf.empty() && sdf.size() != n))
    throw std::invalid_argument("border_pairs: points, graph, labels and SDF differ in size");
  if (sdf_sample_stride < 1) throw std::invalid_argument("border_pairs: the SDF's sample stride must be at least 1");
  std::size_t k = 0;
  for (std::size_t l : labels) k = std::max(k, l + 1);
  std::vector<double> inside(k, 0.);
  std::vector<std::size_t> size(k, 0);
  std::vector<detail::Moments> moments(k);
  // (a, b) -> summed weight and entries of both directions.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> across;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = labels[i];
    ++size[a];
    moments[a].add(points[i].x(), points[i].y(), points[i].z());
    for (std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e) {
      const std::size_t j = graph.target(e);
      if (j == i) continue;
      const double w = LI::cut_weight(features.relation(e), options.concavity_scale, options.weight_floor);
      const std::size_t b = labels[j];
      if (a == b) {
        inside[a] += w;
      } else {
        auto& x = across[{std::min(a, b), std::max(a, b)}];
        x.first += w;
        x.second += 1.;
      }
    }
  }
  // Stage 5's own medians: a segment most of whose sampled points have no value has none.
  const LI::Segment_thickness thickness(sdf.empty() ? nullptr : &sdf, labels, k, sdf_sample_stride);
  std::vector<Border_pair> out;
  for (const auto& [ab, x] : across) {
    Border_pair p;
    p.a = ab.first;
    p.b = ab.second;
    p.edges = 0.5 * x.second;
    if (p.edges < minimum_edges) continue;
    const double w = 0.5 * x.first;  // the two directions agree up to rounding, as in stage 5
    const double va = inside[p.a] + w, vb = inside[p.b] + w;
    const double cut = va > 0. && vb > 0. ? w / va + w / vb : 0.;
    const bool a_smaller = size[p.a] <= size[p.b];
    p.smaller = std::min(size[p.a], size[p.b]);
    p.score = std::sqrt(double(n)) * cut;
    p.part_score = std::sqrt(double(p.smaller)) * cut;
    p.mean_weight = w / p.edges;
    const double ma = thickness.median_of(p.a), mb = thickness.median_of(p.b);
    if (!sdf.empty()) p.sdf_ratio = ma > 0. && mb > 0. ? std::max(ma, mb) / std::min(ma, mb) : 1.;
    const auto la = moments[p.a].linearity(), lb = moments[p.b].linearity();
    p.linearity_smaller = a_smaller ? la.first : lb.first;
    p.linearity_larger = a_smaller ? lb.first : la.first;
    p.axis_alignment = std::abs(la.second.dot(lb.second));
    out.push_back(p);
  }
  return out;
}

/// Sets `separated` of every pair: the share of `humans` (each one label per point) whose
/// majority labels of segments a and b differ (ties to the smaller label).
inline void set_separation(std::vector<Border_pair>& pairs, const std::vector<std::size_t>& labels,
                           const std::vector<std::vector<int>>& humans) {
  for (auto& p : pairs) p.separated = std::numeric_limits<double>::quiet_NaN();
  if (humans.empty()) return;
  std::vector<std::map<std::size_t, int>> majority(humans.size());
  for (std::size_t h = 0; h < humans.size(); ++h) {
    if (humans[h].size() != labels.size()) throw std::invalid_argument("set_separation: a human labelling differs in size");
    std::map<std::size_t, std::map<int, std::size_t>> count;
    for (std::size_t i = 0; i < labels.size(); ++i) ++count[labels[i]][humans[h][i]];
    for (const auto& [segment, c] : count) {
      int best = 0;
      std::size_t best_count = 0;
      for (const auto& [label, q] : c)
        if (q > best_count) {
          best_count = q;
          best = label;
        }
      majority[h][segment] = best;
    }
  }
  for (auto& p : pairs) {
    std::size_t differ = 0;
    for (const auto& m : majority) differ += m.at(p.a) != m.at(p.b) ? 1 : 0;
    p.separated = double(differ) / double(humans.size());
  }
}

/// Whether stage 5's merging (merge_across_weak_cuts()) would merge the pair alone: its score at
/// least the bound, or a pair of like thickness with a part score at least the like bound.
inline bool merges_as_a_pair(const Border_pair& p, const CGAL::LCCH_segmentation::Weak_cut_merging_options& o) {
  if (p.score >= o.minimum_normalized_cut) return true;
  const bool like_rule = o.like_thickness_ratio >= 1. && std::isfinite(o.like_minimum_part_normalized_cut);
  return like_rule && std::isfinite(p.sdf_ratio) && p.sdf_ratio <= o.like_thickness_ratio &&
         p.part_score >= o.like_minimum_part_normalized_cut;
}

/// The area under the ROC curve: the chance that an item with `positive` set scores above one
/// without (ties count half); NaN when either kind is missing.
inline double rank_auc(const std::vector<double>& score, const std::vector<char>& positive) {
  if (score.size() != positive.size()) throw std::invalid_argument("rank_auc: sizes differ");
  std::vector<std::size_t> order(score.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return score[x] < score[y]; });
  double rank_sum = 0., n1 = 0.;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && score[order[j]] == score[order[i]]) ++j;
    const double mid_rank = 0.5 * double(i + 1 + j);  // ranks i+1 .. j share their mean
    for (std::size_t t = i; t < j; ++t)
      if (positive[order[t]]) {
        rank_sum += mid_rank;
        n1 += 1.;
      }
    i = j;
  }
  const double n0 = double(score.size()) - n1;
  if (n1 == 0. || n0 == 0.) return std::numeric_limits<double>::quiet_NaN();
  return (rank_sum - n1 * (n1 + 1.) / 2.) / (n1 * n0);
}

/// Logistic regression by Newton's method with a small ridge, on standardized columns (the
/// means and deviations of the rows it is fitted on). Deterministic.
struct Logistic_model {
  Eigen::VectorXd mean, scale, weight;  // weight: one per column, then the intercept
  double predict(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd z = (x - mean).cwiseQuotient(scale);
    return z.dot(weight.head(z.size())) + weight[z.size()];
  }
};

inline Logistic_model fit_logistic(const Eigen::MatrixXd& x, const std::vector<char>& y, double ridge = 1e-3,
                                   int iterations = 50) {
  const Eigen::Index rows = x.rows(), cols = x.cols();
  if (rows == 0 || Eigen::Index(y.size()) != rows) throw std::invalid_argument("fit_logistic: no rows, or sizes differ");
  Logistic_model m;
  m.mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd centred = x.rowwise() - m.mean.transpose();
  m.scale = centred.array().square().colwise().mean().sqrt().transpose();
  for (Eigen::Index c = 0; c < cols; ++c)
    if (!(m.scale[c] > 0.)) m.scale[c] = 1.;
  Eigen::MatrixXd z(rows, cols + 1);
  z.leftCols(cols) = centred.array().rowwise() / m.scale.transpose().array();
  z.col(cols).setOnes();
  Eigen::VectorXd target(rows);
  for (Eigen::Index r = 0; r < rows; ++r) target[r] = y[r] ? 1. : 0.;
  const Eigen::MatrixXd ridge_matrix = ridge * Eigen::MatrixXd::Identity(cols + 1, cols + 1);
  m.weight = Eigen::VectorXd::Zero(cols + 1);
  for (int it = 0; it < iterations; ++it) {
    const Eigen::ArrayXd p = 1. / (1. + (-(z * m.weight)).array().exp());
    const Eigen::VectorXd g = z.transpose() * (p.matrix() - target) / double(rows) + ridge * m.weight;
    const Eigen::MatrixXd h =
        z.transpose() * (p * (1. - p)).matrix().asDiagonal() * z / double(rows) + ridge_matrix;
    m.weight -= h.ldlt().solve(g);
  }
  return m;
}

/// Held-out predictions of a logistic fit: each row is predicted by the model fitted on the rows
/// of the other folds (`fold[r]` in 0..folds-1).
inline std::vector<double> cross_validated_logistic(const Eigen::MatrixXd& x, const std::vector<char>& y,
                                                    const std::vector<int>& fold, int folds) {
  if (Eigen::Index(fold.size()) != x.rows()) throw std::invalid_argument("cross_validated_logistic: sizes differ");
  std::vector<double> out(fold.size(), 0.);
  for (int f = 0; f < folds; ++f) {
    std::vector<Eigen::Index> train;
    std::vector<char> train_y;
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (fold[r] != f) {
        train.push_back(r);
        train_y.push_back(y[r]);
      }
    if (train.empty() || train.size() == fold.size()) continue;
    Eigen::MatrixXd tx(Eigen::Index(train.size()), x.cols());
    for (std::size_t t = 0; t < train.size(); ++t) tx.row(Eigen::Index(t)) = x.row(train[t]);
    const Logistic_model m = fit_logistic(tx, train_y);
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (fold[r] == f) out[r] = m.predict(x.row(r).transpose());
  }
  return out;
}

/// What border_pairs() measures on, computed as segment_point_set() computes it at its
/// defaults on a cloud without duplicates of at most `default_simplification_size` points: the
/// points normalized, the kNN graph and estimated normals (stage 0), the relations (stage 1)
/// and the stage-4 shape diameters.
struct Border_inputs {
  std::vector<CGAL::LCCH_segmentation::internal::Point> points;
  CGAL::LCCH_segmentation::Neighborhood_graph graph;
  std::vector<CGAL::LCCH_segmentation::internal::Vector> normals;
  CGAL::LCCH_segmentation::Concave_convex_features features;
  std::vector<double> sdf;
};

inline Border_inputs border_inputs(std::vector<CGAL::LCCH_segmentation::internal::Point> points) {
  namespace LS = CGAL::LCCH_segmentation;
  namespace LI = CGAL::LCCH_segmentation::internal;
  const LS::Segmentation_options options;
  const std::size_t k = LI::number_of_neighbors(CGAL::parameters::default_values());
  Border_inputs in;
  in.points = std::move(points);
  LI::normalize_positions(in.points);
  in.graph = LI::build_neighborhood_graph<CGAL::Sequential_tag>(in.points, k, LI::Progress());
  LI::estimate_normals<CGAL::Sequential_tag>(in.graph, LI::number_of_normal_neighbors(options.number_of_normal_neighbors, k),
                                             in.normals, LI::Progress());
  in.features = LI::compute_features<CGAL::Sequential_tag>(in.graph, in.normals, options.features);
  LI::shape_diameter_function<CGAL::Sequential_tag>(in.graph, in.normals, options.sdf, in.sdf);
  return in;
}

/// The borders of one model's segmentation, with the humans' separation.
struct Model_borders {
  int model = 0;
  std::string category;
  std::vector<Border_pair> pairs;  ///< `a`, `b`: indices into `segment_id`
  std::vector<int> segment_id;     ///< the id in the .seg file of each segment, in order of first sample
};

/// For `model`: the runner's `count` samples drawn with `model_seed(seed, model)` (the points of
/// psb_benchmark's run with that seed), each labelled by its face in `<seg_dir>/<model>.seg`;
/// border_inputs() on them, then border_pairs() at stage 5's defaults and set_separation()
/// against the humans (each sample labelled by its face). Throws std::runtime_error when a file
/// is missing or does not fit the mesh.
inline Model_borders model_borders(const std::string& data_dir, const std::string& seg_dir, int model,
                                   std::size_t count, std::uint64_t seed) {
  Model_borders out;
  out.model = model;
  const ModelData data = load_model(data_dir, model);
  out.category = data.category;
  const std::string seg = (std::filesystem::path(seg_dir) / (std::to_string(model) + ".seg")).string();
  if (!std::filesystem::exists(seg)) throw std::runtime_error("no " + seg);
  const std::vector<int> faces = read_seg(seg, data.context.num_faces);
  const Samples samples = sample_uniform(data.mesh, count, model_seed(seed, model));
  const std::size_t n = samples.size();
  std::vector<CGAL::LCCH_segmentation::internal::Point> points;
  points.reserve(n);
  for (const auto& p : samples.points) points.emplace_back(p[0], p[1], p[2]);
  // Labels 0..K-1 in order of first appearance.
  std::map<int, std::size_t> id;
  std::vector<std::size_t> labels(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = id.emplace(faces[samples.faces[i]], id.size());
    if (it.second) out.segment_id.push_back(it.first->first);
    labels[i] = it.first->second;
  }
  std::vector<std::vector<int>> humans;
  for (const auto& h : data.humans) {
    std::vector<int> l(n);
    for (std::size_t i = 0; i < n; ++i) l[i] = h.labels[samples.faces[i]];
    humans.push_back(std::move(l));
  }
  const Border_inputs in = border_inputs(std::move(points));
  out.pairs = border_pairs(in.points, in.graph, in.features, in.sdf, labels,
                           CGAL::LCCH_segmentation::Weak_cut_merging_options(),
                           CGAL::LCCH_segmentation::Segmentation_options().sdf.sample_stride);
  set_separation(out.pairs, labels, humans);
  return out;
}

}  // namespace psb

#endif  // LCCH_PSB_BORDER_ANALYSIS_H
