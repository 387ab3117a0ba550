// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Defines a named parameter of the package: its tag in CGAL::LCCH_segmentation::internal_np and
// its factory function in CGAL::LCCH_segmentation::parameters. Use at global scope, in the
// header of the stage that reads the parameter (its doxygen block documents it).

#ifndef CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H
#define CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H

#include <CGAL/LCCH_segmentation/parameters.h>

#define CGAL_LCCH_DEFINE_NAMED_PARAMETER(NAME)                                               \
  namespace CGAL {                                                                           \
  namespace LCCH_segmentation {                                                              \
  namespace internal_np {                                                                    \
  enum NAME##_t { NAME };                                                                    \
  }                                                                                          \
  namespace parameters {                                                                     \
  template <typename T>                                                                      \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)             \
  {                                                                                          \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                 \
  }                                                                                          \
  }                                                                                          \
  }                                                                                          \
  }

// Reads a named parameter of the package with a default.
#define CGAL_LCCH_GET_PARAMETER(NP, NAME, DEFAULT)                                           \
  CGAL::parameters::choose_parameter(                                                        \
    CGAL::parameters::get_parameter(NP, CGAL::LCCH_segmentation::internal_np::NAME), DEFAULT)

#endif // CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H
