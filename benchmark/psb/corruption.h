// Princeton Segmentation Benchmark runner: corruptions of the sampled points, the defects of a
// scan (psb_benchmark --corrupt; SPEC.md, "Scans").
//
// A condition is one step or several joined by '+', applied in the order written
// ("onesided+noise:1": the view first, then the noise). The steps:
//   noise:S      every point moves by a Gaussian of standard deviation S times the spacing on
//                each coordinate. The spacing is the median, over the samples of the clean
//                cloud, of the distance to the nearest other sample (CGAL's kd-tree).
//   ramp:R       each point is kept with a probability falling linearly from 1 to 1/R along a
//                direction drawn per model, over the extent of the points along it.
//   holes:N[:F]  N centres drawn among the points that lie on the surface; every point within
//                F times the diagonal of the clean cloud's bounding box of a centre goes
//                (F = 0.05 by default: at 20,000 points about 20 spacings, 10 to 45 by model).
//   stray:F      round(F n) points (n: the points at this step) uniform in the clean cloud's
//                bounding box, without a face: the methods label them, the transfer to the
//                faces and the scores leave them out.
//   onesided     a view from a direction d drawn per model: a sample stays when its face faces d
//                (n . d > 0) and the ray from its place on the surface toward d meets no other
//                face (an AABB tree of the mesh), i.e. what a camera far along d would see.
//                Stray points stay (a scanner's outliers are in its view). Only the faces that
//                keep a sample are scored.
// Lengths come from the clean cloud, so that a step means the same wherever it stands in a
// condition. Randomness: a step draws from its own generator, seeded by (--seed, model, the
// step's kind, how many steps of that kind come before it in the condition). So noise:0.5 and
// noise:1 move each point of the same cloud along the same deviates, ramp:5 and ramp:10 share a
// direction, holes:4's centres are holes:8's first four, and onesided looks from the same
// direction alone and in "onesided+noise:1"; none of it depends on the threads or other models.
#ifndef LCCH_PSB_CORRUPTION_H
#define LCCH_PSB_CORRUPTION_H

#include "psb/mesh.h"
#include "psb/sampling.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

enum class Corruption_kind { noise, ramp, holes, stray, onesided };

/// One step of a condition; `amount` is noise's S, ramp's R, holes' N or stray's F.
struct Corruption_step {
  Corruption_kind kind = Corruption_kind::noise;
  double amount = 0;
  double radius = 0.05;  ///< holes: the radius, a fraction of the bounding-box diagonal
};

/// A condition: its steps, in order.
struct Corruption {
  std::vector<Corruption_step> steps;
  bool restricts_faces() const {
    return std::any_of(steps.begin(), steps.end(),
                       [](const Corruption_step& s) { return s.kind == Corruption_kind::onesided; });
  }
};

inline const char* kind_name(Corruption_kind k) {
  switch (k) {
    case Corruption_kind::noise: return "noise";
    case Corruption_kind::ramp: return "ramp";
    case Corruption_kind::holes: return "holes";
    case Corruption_kind::stray: return "stray";
    case Corruption_kind::onesided: return "onesided";
  }
  return "";
}

inline std::string step_text(const Corruption_step& s) {
  char buf[80];
  if (s.kind == Corruption_kind::onesided) return kind_name(s.kind);
  if (s.kind == Corruption_kind::holes && s.radius != 0.05)
    std::snprintf(buf, sizeof buf, "%s:%g:%g", kind_name(s.kind), s.amount, s.radius);
  else
    std::snprintf(buf, sizeof buf, "%s:%g", kind_name(s.kind), s.amount);
  return buf;
}

/// The condition's name as the CSV and the summary give it: its steps, canonical, joined by '+'.
inline std::string corruption_name(const Corruption& c) {
  std::string name;
  for (const auto& s : c.steps) name += (name.empty() ? "" : "+") + step_text(s);
  return name;
}

namespace detail {

inline const char* corruption_syntax() {
  return "noise:S (S > 0, in spacings), ramp:R (R >= 1), holes:N[:F] (N >= 1 holes, radius F of the "
         "diagonal, 0 < F <= 1, default 0.05), stray:F (0 < F <= 1), onesided";
}

inline double corruption_number(const std::string& value, const std::string& step) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (value.empty() || used != value.size() || !std::isfinite(v))
    throw std::invalid_argument("--corrupt: '" + step + "': '" + value + "' is not a number");
  return v;
}

inline Corruption_step parse_corruption_step(const std::string& text) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ':') parts.emplace_back();
    else parts.back() += c;
  }
  const std::string& kind = parts[0];
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("--corrupt: '" + text + "': " + why + " (modes: " + corruption_syntax() + ")");
  };
  Corruption_step s;
  if (kind == "onesided") {
    if (parts.size() != 1) throw fail("onesided takes no value");
    s.kind = Corruption_kind::onesided;
    return s;
  }
  if (kind == "noise") s.kind = Corruption_kind::noise;
  else if (kind == "ramp") s.kind = Corruption_kind::ramp;
  else if (kind == "holes") s.kind = Corruption_kind::holes;
  else if (kind == "stray") s.kind = Corruption_kind::stray;
  else throw fail("unknown mode '" + kind + "'");
  const std::size_t values = s.kind == Corruption_kind::holes ? 2 : 1;
  if (parts.size() < 2) throw fail(kind + " needs a value");
  if (parts.size() > values + 1) throw fail("too many values");
  s.amount = corruption_number(parts[1], text);
  if (parts.size() == 3) s.radius = corruption_number(parts[2], text);
  switch (s.kind) {
    case Corruption_kind::noise:
      if (!(s.amount > 0)) throw fail("the noise's S must be positive");
      break;
    case Corruption_kind::ramp:
      if (!(s.amount >= 1)) throw fail("the ramp's ratio R must be at least 1");
      break;
    case Corruption_kind::holes:
      if (!(s.amount >= 1) || s.amount != std::floor(s.amount) || s.amount > 1e6)
        throw fail("the number of holes must be a whole number from 1 to 1e6");
      if (!(s.radius > 0 && s.radius <= 1)) throw fail("the holes' radius F must be in (0, 1]");
      break;
    case Corruption_kind::stray:
      // Capped at 1: a larger share is a cloud of outliers, and a typo like 10 for 0.10 would
      // multiply the run's memory.
      if (!(s.amount > 0 && s.amount <= 1)) throw fail("the stray share F must be in (0, 1]");
      break;
    case Corruption_kind::onesided: break;
  }
  return s;
}

}  // namespace detail

/// One condition, its steps joined by '+'. Throws std::invalid_argument with the modes' syntax.
inline Corruption parse_corruption(const std::string& text) {
  Corruption c;
  std::string step;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != '+') {
      if (text[i] != ' ' && text[i] != '\t') step += text[i];
      continue;
    }
    if (step.empty()) throw std::invalid_argument("--corrupt: empty step in '" + text + "'");
    c.steps.push_back(detail::parse_corruption_step(step));
    step.clear();
  }
  return c;
}

/// Conditions separated by commas ("noise:0.5,onesided+noise:1"). Throws on an empty list.
inline std::vector<Corruption> parse_corruption_list(const std::string& text) {
  std::vector<Corruption> out;
  std::string item;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != ',') {
      item += text[i];
      continue;
    }
    if (item.find_first_not_of(" \t") != std::string::npos) out.push_back(parse_corruption(item));
    item.clear();
  }
  if (out.empty()) throw std::invalid_argument("--corrupt: empty list (modes: " + std::string(detail::corruption_syntax()) + ")");
  return out;
}

// ------------------------------------------------------------------------------------------
// Lengths of the clean cloud
// ------------------------------------------------------------------------------------------

/// The median, over the points, of the distance to the nearest other point (CGAL's kd-tree,
/// Orthogonal_k_neighbor_search with k = 2: the point itself and its nearest neighbour). Of an
/// even count, the mean of the two middle values. Throws std::invalid_argument under 2 points.
inline double median_spacing(const std::vector<Point3>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_map = CGAL::Pointer_property_map<Kernel::Point_3>::type;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Point_map, CGAL::Search_traits_3<Kernel>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  if (points.size() < 2) throw std::invalid_argument("psb::median_spacing: needs at least 2 points");
  std::vector<Kernel::Point_3> cgal_points(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) cgal_points[i] = {points[i][0], points[i][1], points[i][2]};
  const Point_map map = CGAL::make_property_map(cgal_points);
  std::vector<std::size_t> ids(points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  Search::Tree tree(ids.begin(), ids.end(), Search::Tree::Splitter(), Traits(map));
  tree.build();
  std::vector<double> nearest(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The query point is among its own two nearest; an exact duplicate may come first, so the
    // neighbour is the first result that is another index, not the first at a positive distance.
    Search search(tree, cgal_points[i], 2, 0, true, Search::Distance(map));
    for (auto it = search.begin(); it != search.end(); ++it)
      if (it->first != i) {
        nearest[i] = std::sqrt(it->second);
        break;
      }
  }
  const std::size_t mid = nearest.size() / 2;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(mid), nearest.end());
  const double upper = nearest[mid];
  if (nearest.size() % 2 == 1) return upper;
  const double lower = *std::max_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

/// The lengths every step takes from the clean cloud.
struct Corruption_frame {
  double spacing = 0;  ///< median_spacing()
  Point3 lo{0, 0, 0}, hi{0, 0, 0};  ///< axis-aligned bounding box
  double diagonal = 0;
};

inline Corruption_frame corruption_frame(const Samples& clean) {
  Corruption_frame f;
  f.spacing = median_spacing(clean.points);
  f.lo = f.hi = clean.points.front();
  for (const auto& p : clean.points)
    for (int k = 0; k < 3; ++k) {
      f.lo[k] = std::min(f.lo[k], p[k]);
      f.hi[k] = std::max(f.hi[k], p[k]);
    }
  f.diagonal = distance(f.lo, f.hi);
  return f;
}

// ------------------------------------------------------------------------------------------
// The steps
// ------------------------------------------------------------------------------------------

/// The cloud as a condition leaves it.
struct Corrupted_samples {
  Samples samples;            ///< points and their faces; face -1: a stray point
  std::vector<long> source;   ///< per point, its index among the clean samples; -1: stray
  std::vector<Point3> normals;  ///< per point, its face's normal; a random unit vector if stray
  /// Empty: every face is scored. Otherwise 1 for the faces that kept a sample in the
  /// condition's one-sided view (after two such views, in both).
  std::vector<char> scored_faces;
  std::vector<Point3> directions;    ///< the ramps' and views' directions, in step order
  std::vector<Point3> hole_centres;  ///< where the holes were cut
};

/// The generator of a condition's step: (run seed, model) as the sampling's, then the step's
/// kind and its rank among the condition's steps of that kind.
inline std::uint64_t corruption_step_seed(std::uint64_t seed, int model, Corruption_kind kind, int occurrence) {
  std::uint64_t state = model_seed(seed, model) ^ 0x636F727275707421ull;  // "corrupt!": not the sampling's stream
  state = splitmix64(state) ^ (static_cast<std::uint64_t>(kind) + 1) * 0x9E3779B97F4A7C15ull;
  state = splitmix64(state) ^ static_cast<std::uint64_t>(occurrence) * 0xD1B54A32D192ED03ull;
  return splitmix64(state);
}

/// Standard normal deviates from our generator by Box-Muller, rather than <random>'s
/// normal_distribution, whose algorithm differs between standard libraries.
class Normal_generator {
public:
  explicit Normal_generator(Random_generator& rng) : rng_(rng) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - rng_.uniform();  // in (0, 1]: log(u1) is finite
    const double u2 = rng_.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1)), a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

private:
  Random_generator& rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// A direction uniform on the unit sphere.
inline Point3 random_direction(Random_generator& rng) {
  const double z = 2.0 * rng.uniform() - 1.0, a = 6.283185307179586 * rng.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(a), s * std::sin(a), z};
}

/// Keeps the points i with keep[i], in order.
inline void keep_points(Corrupted_samples& c, const std::vector<char>& keep) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (!keep[i]) continue;
    c.samples.points[j] = c.samples.points[i];
    c.samples.faces[j] = c.samples.faces[i];
    c.source[j] = c.source[i];
    c.normals[j] = c.normals[i];
    ++j;
  }
  c.samples.points.resize(j);
  c.samples.faces.resize(j);
  c.source.resize(j);
  c.normals.resize(j);
}

inline void apply_noise(Corrupted_samples& c, double sigma, Random_generator& rng) {
  Normal_generator normal(rng);
  for (auto& p : c.samples.points)
    for (double& x : p) x += sigma * normal.next();
}

inline void apply_ramp(Corrupted_samples& c, double ratio, Random_generator& rng) {
  const Point3 d = random_direction(rng);
  c.directions.push_back(d);
  if (c.samples.points.empty()) return;
  std::vector<double> t(c.samples.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Point3& p = c.samples.points[i];
    t[i] = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
  }
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  const double t0 = *lo, extent = *hi - *lo;
  std::vector<char> keep(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = extent > 0 ? (t[i] - t0) / extent : 0.0;
    const double p = 1.0 - (1.0 - 1.0 / ratio) * u;  // 1 at the near end, 1/ratio at the far end
    keep[i] = rng.uniform() < p;
  }
  keep_points(c, keep);
}

inline void apply_holes(Corrupted_samples& c, std::size_t count, double radius, Random_generator& rng) {
  std::vector<std::size_t> surface;
  for (std::size_t i = 0; i < c.samples.size(); ++i)
    if (c.samples.faces[i] >= 0) surface.push_back(i);
  count = std::min(count, surface.size());
  std::vector<Point3> centres;
  for (std::size_t k = 0; k < count; ++k) {  // partial Fisher-Yates: distinct centres
    const std::size_t j = k + static_cast<std::size_t>(rng.uniform() * static_cast<double>(surface.size() - k));
    std::swap(surface[k], surface[std::min(j, surface.size() - 1)]);
    centres.push_back(c.samples.points[surface[k]]);
  }
  // N balls against n points: 8 x 20,000 distances, cheaper than building a tree.
  std::vector<char> keep(c.samples.size(), 1);
  for (std::size_t i = 0; i < keep.size(); ++i)
    for (const Point3& q : centres)
      if (distance(c.samples.points[i], q) <= radius) {
        keep[i] = 0;
        break;
      }
  keep_points(c, keep);
  c.hole_centres.insert(c.hole_centres.end(), centres.begin(), centres.end());
}

inline void apply_stray(Corrupted_samples& c, double share, const Corruption_frame& frame, Random_generator& rng) {
  const std::size_t count = static_cast<std::size_t>(std::llround(share * static_cast<double>(c.samples.size())));
  for (std::size_t k = 0; k < count; ++k) {
    Point3 p;
    for (int a = 0; a < 3; ++a) p[a] = frame.lo[a] + rng.uniform() * (frame.hi[a] - frame.lo[a]);
    c.samples.points.push_back(p);
    c.samples.faces.push_back(-1);
    c.source.push_back(-1);
    c.normals.push_back(random_direction(rng));  // what --face-normals gives a point without a face
  }
}

/// Per sample of `samples` on the surface, whether a camera far along `d` sees it: its face faces
/// d (n . d > 0) and the ray from its clean position toward d meets no other face of `mesh`.
/// Stray points (face -1) count as seen.
inline std::vector<char> visible_from(const Mesh& mesh, const Samples& clean, const Corrupted_samples& c,
                                      const Point3& d) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Iterator = std::vector<Kernel::Triangle_3>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Iterator>>>;
  std::vector<Kernel::Triangle_3> triangles;
  std::vector<int> face_of;  // triangle -> face: degenerate faces hide nothing and stay out
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto point = [&](int k) {
      const Point3& v = mesh.vertices[mesh.faces[f][k]];
      return Kernel::Point_3(v[0], v[1], v[2]);
    };
    const Kernel::Triangle_3 t(point(0), point(1), point(2));
    if (t.is_degenerate()) continue;
    triangles.push_back(t);
    face_of.push_back(static_cast<int>(f));
  }
  Tree tree(triangles.begin(), triangles.end());
  tree.build();
  const Kernel::Vector_3 towards(d[0], d[1], d[2]);
  std::vector<char> seen(c.samples.size(), 1);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const int f = c.samples.faces[i];
    if (f < 0) continue;
    const Point3 n = face_normal(mesh, static_cast<std::size_t>(f));
    if (!(n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0)) {
      seen[i] = 0;
      continue;
    }
    // From the sample's place on the surface, not its noisy position: a point pushed inside by
    // noise would otherwise be hidden by its own face.
    const Point3& p = clean.points[static_cast<std::size_t>(c.source[i])];
    const Kernel::Ray_3 ray(Kernel::Point_3(p[0], p[1], p[2]), towards);
    const auto own_face = [&](Iterator it) { return face_of[static_cast<std::size_t>(it - triangles.begin())] == f; };
    if (tree.first_intersected_primitive(ray, own_face)) seen[i] = 0;
  }
  return seen;
}

inline void apply_one_sided(Corrupted_samples& c, const Mesh& mesh, const Samples& clean, Random_generator& rng) {
  const Point3 d = random_direction(rng);
  c.directions.push_back(d);
  keep_points(c, visible_from(mesh, clean, c, d));
  std::vector<char> kept(mesh.faces.size(), 0);
  for (int f : c.samples.faces)
    if (f >= 0) kept[static_cast<std::size_t>(f)] = 1;
  if (c.scored_faces.empty()) c.scored_faces = std::move(kept);
  else
    for (std::size_t f = 0; f < kept.size(); ++f) c.scored_faces[f] = c.scored_faces[f] && kept[f];
}

/// The steps of `corruption` applied in order to the clean samples of `mesh`, with the
/// generators of (seed, model). Throws std::invalid_argument when the clean cloud has under 2
/// points, std::runtime_error when the condition leaves no point on the surface (the model then
/// fails for every point method of the condition).
inline Corrupted_samples corrupt(const Mesh& mesh, const Samples& clean, const Corruption& corruption,
                                 std::uint64_t seed, int model) {
  const Corruption_frame frame = corruption_frame(clean);
  Corrupted_samples c;
  c.samples = clean;
  c.source.resize(clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) c.source[i] = static_cast<long>(i);
  c.normals = sample_face_normals(mesh, clean);
  int occurrences[5] = {0, 0, 0, 0, 0};
  for (const Corruption_step& s : corruption.steps) {
    Random_generator rng(corruption_step_seed(seed, model, s.kind, occurrences[static_cast<int>(s.kind)]++));
    switch (s.kind) {
      case Corruption_kind::noise: apply_noise(c, s.amount * frame.spacing, rng); break;
      case Corruption_kind::ramp: apply_ramp(c, s.amount, rng); break;
      case Corruption_kind::holes:
        apply_holes(c, static_cast<std::size_t>(s.amount), s.radius * frame.diagonal, rng);
        break;
      case Corruption_kind::stray: apply_stray(c, s.amount, frame, rng); break;
      case Corruption_kind::onesided: apply_one_sided(c, mesh, clean, rng); break;
    }
  }
  if (std::none_of(c.samples.faces.begin(), c.samples.faces.end(), [](int f) { return f >= 0; }))
    throw std::runtime_error(corruption_name(corruption) + " left no point on the surface");
  return c;
}

}  // namespace psb

#endif  // LCCH_PSB_CORRUPTION_H
