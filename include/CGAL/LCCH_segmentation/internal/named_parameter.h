// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reads a named parameter of the package (parameters.h) with a default.

#ifndef CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H
#define CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H

#include <CGAL/LCCH_segmentation/parameters.h>

#define CGAL_LCCH_GET_PARAMETER(NP, NAME, DEFAULT)                                           \
  CGAL::parameters::choose_parameter(                                                        \
    CGAL::parameters::get_parameter(NP, CGAL::LCCH_segmentation::internal_np::NAME), DEFAULT)

#endif // CGAL_LCCH_SEGMENTATION_INTERNAL_NAMED_PARAMETER_H
