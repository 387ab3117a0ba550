// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Internal representation of the input: positions and normals copied into contiguous
// double-precision arrays, checked once, so that every stage indexes points 0..n-1.

#ifndef CGAL_LCCH_SEGMENTATION_INTERNAL_POINT_CLOUD_H
#define CGAL_LCCH_SEGMENTATION_INTERNAL_POINT_CLOUD_H

#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {
namespace internal {

// Every computation of the package runs in double precision on this kernel: the input's
// own kernel is used only to read and write the user's property maps.
typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

inline bool is_finite(const Point& p)
{
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

inline bool is_finite(const Vector& v)
{
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

template <typename P>
Point to_internal_point(const P& p)
{
  return Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <typename V>
Vector to_internal_vector(const V& v)
{
  return Vector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
}

inline std::string to_string(const Point& p)
{
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

// The number of ids a labelling needs: one more than its largest id, 0 when it is empty.
inline std::size_t number_of_ids(const std::vector<std::size_t>& ids)
{
  std::size_t count = 0;
  for(std::size_t id : ids)
    count = (std::max)(count, id + 1);
  return count;
}

// Relabels region ids contiguously, in the order of first appearance by point index (stage 4
// and the merging across weak cuts).
inline std::vector<std::size_t> relabel_by_first_appearance(const std::vector<std::size_t>& ids,
                                                            std::size_t number_of_ids)
{
  std::vector<std::size_t> map(number_of_ids, std::size_t(-1));
  std::vector<std::size_t> out(ids.size());
  std::size_t next = 0;
  for(std::size_t i = 0; i < ids.size(); ++i)
  {
    std::size_t& m = map[ids[i]];
    if(m == std::size_t(-1))
      m = next++;
    out[i] = m;
  }
  return out;
}

// How the median of an even number of values is taken.
enum class Even_median
{
  upper, // the upper of the two middle values
  mean   // their mean
};

// The median of a set of values (0 for none): the value at index size / 2 once sorted, or for an
// even count and `Even_median::mean` the mean of the two middle values. The upper median is the
// thickness of a region in stages 4 and 5, the typical spacing, residual or cut; the SDF of a
// point takes the mean, as the MAD test it feeds is defined.
inline double median(std::vector<double> values, Even_median even = Even_median::upper)
{
  if(values.empty())
    return 0.;
  const std::ptrdiff_t h = std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), values.begin() + h, values.end());
  const double m = values[std::size_t(h)];
  if(even == Even_median::upper || values.size() % 2 != 0)
    return m;
  return (m + *std::max_element(values.begin(), values.begin() + h)) / 2.;
}

// Whether a point's entry in a vector of shape diameters holds one (stage 5 reads
// `no_sdf_value`, and any value that is not finite and positive, as none).
inline bool is_shape_diameter(double sdf) { return sdf > 0. && std::isfinite(sdf); }

// A property map from an index 0..n-1 to an element of an array (points, normals, ...).
template <typename T>
struct Indexed_map
{
  typedef std::uint32_t key_type;
  typedef T value_type;
  typedef T& reference;
  typedef boost::lvalue_property_map_tag category;

  T* data = nullptr;

  Indexed_map() = default;
  explicit Indexed_map(std::vector<T>& v) : data(v.data()) {}
  explicit Indexed_map(const std::vector<T>& v) : data(const_cast<T*>(v.data())) {}

  T& operator[](key_type i) const { return data[i]; }
  friend T& get(const Indexed_map& map, key_type i) { return map.data[i]; }
  friend void put(const Indexed_map& map, key_type i, const T& value) { map.data[i] = value; }
};

// Whether a range without an explicit normal map carries normals (Point_set_3 decides at run time).
template <typename PointRange>
bool range_has_normals(const PointRange&, bool has_normal_map_parameter)
{
  return has_normal_map_parameter;
}

template <typename P, typename V>
bool range_has_normals(const CGAL::Point_set_3<P, V>& points, bool has_normal_map_parameter)
{
  return has_normal_map_parameter || points.has_normal_map();
}

// True when the named parameters carry the given tag.
template <typename NamedParameters, typename Tag>
constexpr bool has_parameter()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value;
}

// Progress reporting with CGAL's `callback` convention; `report` returns false when the user
// asked to stop. A stage maps its own [0,1] into the window [begin, end] of the whole job.
// Windows share one state: calls to the user's callback never overlap (parallel loops report
// from worker threads), the advancement it receives never decreases, and once it has returned
// false it is not called again and every later `report` returns false.
struct Progress
{
  struct State
  {
    std::mutex mutex;
    double last = 0.;
    bool stopped = false;
  };
  std::function<bool(double)> callback;
  double begin = 0.;
  double end = 1.;
  std::shared_ptr<State> state = std::make_shared<State>();

  bool report(double advancement) const
  {
    if(!callback)
      return true;
    std::lock_guard<std::mutex> lock(state->mutex);
    if(state->stopped)
      return false;
    const double t = begin + (end - begin) * (std::min)(1., (std::max)(0., advancement));
    state->last = (std::max)(state->last, t);
    state->stopped = !callback(state->last);
    return !state->stopped;
  }

  bool stopped() const
  {
    std::lock_guard<std::mutex> lock(state->mutex);
    return state->stopped;
  }

  Progress window(double from, double to) const
  {
    Progress p;
    p.callback = callback;
    p.begin = begin + (end - begin) * from;
    p.end = begin + (end - begin) * to;
    p.state = state;
    return p;
  }
};

// Thrown inside the package when the callback returned false; public entry points catch it.
struct Cancelled
{};

// The largest magnitude of a coordinate that the package accepts.
constexpr double maximum_coordinate = 1e100;

// Copies the positions of a range into `out`, checking that every coordinate is finite.
template <typename PointRange, typename PointMap>
void copy_points(const PointRange& points, PointMap point_map, std::vector<Point>& out)
{
  out.clear();
  out.reserve(static_cast<std::size_t>(std::distance(points.begin(), points.end())));
  std::size_t index = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++index)
  {
    const Point p = to_internal_point(get(point_map, *it));
    if(!is_finite(p))
      throw Invalid_input_error("point " + std::to_string(index) + " has a non-finite coordinate " +
                                to_string(p));
    // Beyond this, the products of three coordinates in the ray-triangle predicates of the SDF
    // overflow (at 1e140 they did), and squared distances soon after.
    if(!(std::abs(p.x()) <= maximum_coordinate && std::abs(p.y()) <= maximum_coordinate &&
         std::abs(p.z()) <= maximum_coordinate))
      throw Invalid_input_error("point " + std::to_string(index) + " has a coordinate of magnitude above 1e100 " +
                                to_string(p) + "; scale the input down");
    out.push_back(p);
  }
}

// Moves and scales the points, only when needed, so that the stages see coordinates of order
// their extent around the origin. Far from the origin (centre of the bounding box farther than
// its diagonal) the offset takes the digits the stages need: the snowman moved by 1e7 gave a
// Rand index of 0.46 against itself; the points are then centred. A diagonal above 1e50 or
// below 1e-50 makes products of three coordinates (ray-triangle predicates) overflow or
// underflow; the points are then scaled by a power of two, which is exact. The segmentation is
// invariant to both; a cloud around the origin of a usual size is left bit for bit. (Sizes are
// max norms of the box.)
// The frame of normalize_positions(): a point p goes to scale * (p - centre).
struct Position_frame
{
  Vector centre = Vector(0., 0., 0.);
  double scale = 1.;
  bool identity = true;

  Point operator()(const Point& p) const
  {
    return identity ? p : CGAL::ORIGIN + scale * ((p - CGAL::ORIGIN) - centre);
  }
};

inline Position_frame position_frame(const std::vector<Point>& points)
{
  Position_frame frame;
  if(points.empty())
    return frame;
  CGAL::Bbox_3 box = points.front().bbox();
  for(const Point& p : points)
    box += p.bbox();
  // Max norms: squares of tiny extents underflow.
  const double extent = (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  const Vector centre(0.5 * box.xmin() + 0.5 * box.xmax(), 0.5 * box.ymin() + 0.5 * box.ymax(),
                      0.5 * box.zmin() + 0.5 * box.zmax());
  const bool far = (std::max)({std::abs(centre.x()), std::abs(centre.y()), std::abs(centre.z())}) > extent;
  const bool extreme = extent > 0. && (extent > 1e50 || extent < 1e-50);
  if(!far && !extreme)
    return frame;
  int exponent = 0;
  std::frexp(extent, &exponent);
  frame.identity = false;
  frame.scale = extreme ? std::ldexp(1., -exponent) : 1.;
  if(far)
    frame.centre = centre;
  return frame;
}

// Moves `points` into their frame and returns it (for a viewpoint given with them).
inline Position_frame normalize_positions(std::vector<Point>& points)
{
  const Position_frame frame = position_frame(points);
  if(!frame.identity)
    for(Point& p : points)
      p = frame(p);
  return frame;
}

// Copies and normalizes the normals of a range; a zero or non-finite normal is an error.
template <typename PointRange, typename NormalMap>
void copy_normals(const PointRange& points, NormalMap normal_map, std::vector<Vector>& out)
{
  out.clear();
  out.reserve(static_cast<std::size_t>(std::distance(points.begin(), points.end())));
  std::size_t index = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++index)
  {
    const Vector n = to_internal_vector(get(normal_map, *it));
    const double length = std::sqrt(n.squared_length());
    if(!is_finite(n))
      throw Invalid_input_error("the normal of point " + std::to_string(index) + " is not finite");
    if(!(length > 1e-30))
      throw Invalid_input_error("the normal of point " + std::to_string(index) +
                                " is zero; remove the normal map to have normals estimated");
    out.push_back(n / length);
  }
}

// Checks the size of a point set for a k-neighborhood and that it is not degenerate to a point.
inline void check_point_count(const std::vector<Point>& points, std::size_t k)
{
  if(points.empty())
    throw Invalid_input_error("the input point set is empty");
  if(points.size() < k + 1)
    throw Invalid_input_error("the input has " + std::to_string(points.size()) +
                              " points; at least " + std::to_string(k + 1) +
                              " are needed for neighborhoods of k = " + std::to_string(k) +
                              " neighbors");
  const Point& first = points.front();
  for(const Point& p : points)
    if(p != first)
      return;
  throw Invalid_input_error("all " + std::to_string(points.size()) + " input points coincide");
}

// Output maps that know how many values they hold: those of CGAL's property containers
// (`Point_set_3`, `Surface_mesh`) have `begin()` and `end()`, and their keys convert to indices.
template <typename Map, typename Key, typename = void>
struct Has_extent : std::false_type
{};

template <typename Map, typename Key>
struct Has_extent<Map, Key,
                  std::void_t<decltype(std::declval<const Map&>().end() - std::declval<const Map&>().begin()),
                              decltype(std::size_t(std::declval<const Key&>()))> > : std::true_type
{};

// Throws when the output map cannot take a value for every element of the range, before any
// work: a map of a smaller point set would be written out of bounds. A map that does not know
// its extent (one over a raw array or a std::vector, `CGAL::make_property_map()`) cannot be
// checked; its size is the caller's precondition.
template <typename PointRange, typename OutputMap>
void check_output_map(const PointRange& points, const OutputMap& output_map, const char* what)
{
  typedef typename std::iterator_traits<decltype(points.begin())>::value_type Key;
  if constexpr(Has_extent<OutputMap, Key>::value)
  {
    const std::size_t extent = std::size_t(output_map.end() - output_map.begin());
    std::size_t index = 0, count = 0;
    for(auto it = points.begin(); it != points.end(); ++it, ++index)
      if(std::size_t(*it) >= extent)
        ++count;
    if(count > 0)
      throw Invalid_input_error(std::string("the ") + what + " holds " + std::to_string(extent) +
                                " values, fewer than the input needs (" + std::to_string(count) + " of its " +
                                std::to_string(index) + " points have no place in it)");
  }
}

// Throws when `count` ids 0..count-1 do not fit the integer value type of the output map.
template <typename Label>
void check_label_range(std::size_t count, const char* what)
{
  static_assert(std::is_arithmetic<Label>::value, "the label map must have an arithmetic value type");
  if(count > 0 && double(count - 1) > double((std::numeric_limits<Label>::max)()))
    throw Invalid_input_error(std::string("the ") + what + " cannot hold the " + std::to_string(count) +
                              " ids 0.." + std::to_string(count - 1) + " of the result: its value type's largest value is " +
                              std::to_string((std::numeric_limits<Label>::max)()));
}

// Writes `value(i)` into the user's property map for the i-th element of the range.
template <typename PointRange, typename OutputMap, typename ValueFunction>
void write_per_point(PointRange& points, OutputMap output_map, const ValueFunction& value)
{
  std::size_t index = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++index)
    put(output_map, *it, value(index));
}

} // namespace internal
} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_INTERNAL_POINT_CLOUD_H
