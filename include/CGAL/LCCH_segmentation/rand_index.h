// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Rand index between two labellings of the same points.

#ifndef CGAL_LCCH_SEGMENTATION_RAND_INDEX_H
#define CGAL_LCCH_SEGMENTATION_RAND_INDEX_H

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationUtilities

  The Rand index of two labellings of the same `n` points: the share of the n(n-1)/2 point
  pairs on which they agree (both put the pair in one segment, or both in different ones).
  1 means identical partitions up to relabelling. Computed in O(n log n) from the contingency
  table. Labels may be any integers. Returns 1 for fewer than two points.
  \tparam LabelA, LabelB models of `LessThanComparable` and `CopyConstructible`: integer types,
          or any other label type ordered by `operator<`.
  \param a, b the two labellings, entry `i` of each for point `i`.
  \pre `a.size() == b.size()`
  \return the Rand index, in [0, 1].
*/
template <typename LabelA, typename LabelB>
double rand_index(const std::vector<LabelA>& a, const std::vector<LabelB>& b)
{
  CGAL_precondition(a.size() == b.size());
  const double n = double(a.size());
  if(a.size() < 2)
    return 1.;
  std::map<std::pair<LabelA, LabelB>, double> joint;
  std::map<LabelA, double> count_a;
  std::map<LabelB, double> count_b;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    joint[std::make_pair(a[i], b[i])] += 1.;
    count_a[a[i]] += 1.;
    count_b[b[i]] += 1.;
  }
  const auto pairs = [](double m) { return m * (m - 1.) / 2.; };
  double same_both = 0., same_a = 0., same_b = 0.;
  for(const auto& j : joint)
    same_both += pairs(j.second);
  for(const auto& c : count_a)
    same_a += pairs(c.second);
  for(const auto& c : count_b)
    same_b += pairs(c.second);
  const double total = pairs(n);
  // Disagreements: pairs together in exactly one of the two labellings.
  return 1. - (same_a + same_b - 2. * same_both) / total;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_RAND_INDEX_H
