// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading point sets with CGAL::IO, with errors that name the problem.

#ifndef CGAL_LCCH_SEGMENTATION_IO_H
#define CGAL_LCCH_SEGMENTATION_IO_H

#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

namespace CGAL {
namespace LCCH_segmentation {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::string lower_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  if(dot == std::string::npos || filename.find_first_of("/\\", dot) != std::string::npos)
    return std::string();
  std::string ext = filename.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationUtilities

  Reads a point set from a PLY, XYZ, OFF or PWN file with `CGAL::IO::read_point_set()` into
  `point_set`, which is cleared first. PLY properties other than positions and normals (such
  as a `label`) are kept as properties of the point set. For an OFF mesh the vertices are read.

  A normal map that the file declares but fills with zeros everywhere is removed, so that
  callers estimate normals instead of dividing by zero.
  \tparam Point the point type of the point set, a CGAL `Point_3`.
  \tparam Vector the vector type of the point set, a CGAL `Vector_3`.
  \param filename the file; its extension (`.ply`, `.xyz`, `.off`, `.pwn`, in any case) gives the format.
  \param point_set receives the points, their normals when the file has them, and its other PLY properties.

  \throws Invalid_input_error if the file cannot be opened, its format is not one of the four,
          it cannot be parsed (truncated, wrong property types), it holds no point, or a
          coordinate is not finite; the message names the file and the problem.
*/
template <typename Point, typename Vector>
void read_point_set(const std::string& filename, CGAL::Point_set_3<Point, Vector>& point_set)
{
  point_set.clear();
  const std::string ext = internal::lower_extension(filename);
  if(ext != "ply" && ext != "xyz" && ext != "off" && ext != "pwn")
    throw Invalid_input_error("cannot read '" + filename +
                              "': unknown format (expected .ply, .xyz, .off or .pwn)");
  {
    std::ifstream probe(filename, std::ios::binary);
    if(!probe)
      throw Invalid_input_error("cannot open '" + filename + "'");
    if(probe.peek() == std::ifstream::traits_type::eof())
      throw Invalid_input_error("'" + filename + "' is empty");
  }
  bool ok = false;
  try
  {
    ok = CGAL::IO::read_point_set(filename, point_set);
  }
  catch(const std::exception& e)
  {
    throw Invalid_input_error("cannot parse '" + filename + "': " + e.what());
  }
  if(!ok)
  {
    point_set.clear();
    throw Invalid_input_error("cannot parse '" + filename + "' as " + ext +
                              " (truncated file, wrong property types or malformed header)");
  }
  if(point_set.empty())
    throw Invalid_input_error("'" + filename + "' holds no point");
  for(auto it = point_set.begin(); it != point_set.end(); ++it)
  {
    const Point& p = point_set.point(*it);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw Invalid_input_error("'" + filename + "': point " + std::to_string(std::size_t(*it)) +
                                " has a non-finite coordinate");
  }
  if(point_set.has_normal_map())
  {
    bool all_zero = true;
    for(auto it = point_set.begin(); it != point_set.end() && all_zero; ++it)
      all_zero = point_set.normal(*it) == CGAL::NULL_VECTOR;
    if(all_zero)
      point_set.remove_normal_map();
  }
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_IO_H
