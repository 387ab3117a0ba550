// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Name tables of the package's option enums, and the two lookups every to_string() and
// *_from_string() of the public headers is made of.

#ifndef CGAL_LCCH_SEGMENTATION_INTERNAL_ENUM_NAMES_H
#define CGAL_LCCH_SEGMENTATION_INTERNAL_ENUM_NAMES_H

#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace LCCH_segmentation {
namespace internal {

/// The name of `value` in `names` (a range of (enumerator, name) pairs).
/// Throws `std::invalid_argument` naming `type_name` if `value` is not in the table.
template <class Names, class Enum>
std::string enum_to_name(const Names& names, Enum value, const char* type_name)
{
  for(const auto& entry : names)
    if(entry.first == value)
      return entry.second;
  throw std::invalid_argument(std::string("to_string(): unknown ") + type_name + " value " +
                              std::to_string(static_cast<long long>(value)));
}

/// The enumerator named `name` in `names`. Throws `std::invalid_argument` whose message is
/// `unknown <what> "<name>"; valid names: <the names, comma separated>`.
template <class Names>
auto enum_from_name(const Names& names, const std::string& name, const char* what)
  -> decltype(std::begin(names)->first) // the member's declared type: the enum
{
  std::string valid;
  for(const auto& entry : names)
  {
    if(name == entry.second)
      return entry.first;
    valid += (valid.empty() ? "" : ", ") + std::string(entry.second);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " \"" + name + "\"; valid names: " + valid);
}

} // namespace internal
} // namespace LCCH_segmentation
} // namespace CGAL
/// \endcond

#endif // CGAL_LCCH_SEGMENTATION_INTERNAL_ENUM_NAMES_H
