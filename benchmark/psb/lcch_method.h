// Princeton Segmentation Benchmark runner: our method, "lcch".
//
// THE ONLY PLACE TO CHANGE to put the package's pipeline on the benchmark: the body of
// Lcch_method::segment() below, and lcch_method_is_placeholder.
//
// TODO(issue 5): the package's one-call pipeline, CGAL::LCCH_segmentation::segment_point_set(),
// does not exist yet. Until it does, "lcch" returns ONE SEGMENT for every model (the same labels
// as "one_segment"), and psb_benchmark prints a warning whenever it runs it. To wire it:
//   1. include <CGAL/LCCH_segmentation/segment_point_set.h> (or whatever the header is called);
//   2. copy `points` (and `*normals` when not null) into the package's input range, e.g. a
//      std::vector<std::pair<Point_3, Vector_3>> with First_of_pair / Second_of_pair maps;
//      without normals, let the pipeline estimate them (its stage 0);
//   3. turn `params` (the --param key=value strings, e.g. "number_of_neighbors" -> "16") into
//      named parameters; reject unknown keys with std::invalid_argument so that a typo on the
//      command line does not silently run the defaults;
//   4. report the pipeline's stages in `times` (e.g. times.add("stage1_lcch", seconds), or wrap
//      calls in times.time("normals", [&] { ... })): each becomes a CSV column time_<stage>;
//   5. return one label per point (>= 0; negative = unlabelled, filled by the runner);
//   6. set lcch_method_is_placeholder to false.
#ifndef LCCH_PSB_LCCH_METHOD_H
#define LCCH_PSB_LCCH_METHOD_H

#include "psb/methods.h"

#include <memory>
#include <vector>

namespace psb {

/// True while "lcch" is the one-segment placeholder below (the runner warns when it runs it).
constexpr bool lcch_method_is_placeholder = true;

struct Lcch_method : Point_method {
  std::vector<int> segment(const Point_list& points, const Point_list* normals, const Method_parameters& params,
                           Stage_times& times) override {
    // TODO(issue 5): CGAL::LCCH_segmentation::segment_point_set(...) goes here.
    (void)normals;
    (void)params;
    (void)times;
    return std::vector<int>(points.size(), 0);
  }
  bool takes_parameters() const override { return true; }
};

inline std::unique_ptr<Point_method> make_lcch_method() { return std::make_unique<Lcch_method>(); }

}  // namespace psb

#endif  // LCCH_PSB_LCCH_METHOD_H
