// shapes_report: runs the whole pipeline on every shape of the generator and prints, per shape,
// the region count after each stage (2: semantic clustering, 3: variational merging, 4: SDF
// merging, 5: graph cut), the Rand index against the ground truth after each stage, and the
// time of every stage. Used for the figures of the issue notes.
//
//   shapes_report [-n POINTS] [--noise SIGMA] [--seed S] [--sequential] [--shapes a,b,...]

#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

template <typename Tag>
std::size_t run(const std::vector<K::Point_3>& points, int last_stage, std::vector<int>& labels,
                LS::Segmentation_report& report)
{
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  labels.assign(points.size(), -1);
  return LS::segment_point_set<Tag>(
    indices, CGAL::make_property_map(labels),
    LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(const_cast<std::vector<K::Point_3>&>(points))),
                LP::last_stage(last_stage), LP::segmentation_report(&report)));
}

int main(int argc, char** argv)
{
  std::size_t n = 50000;
  double noise = 0.;
  unsigned int seed = 1;
  bool sequential = false;
  std::vector<LS::Sample_shape> shapes = LS::all_sample_shapes();
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "-n" && a + 1 < argc)
      n = std::size_t(std::atof(argv[++a]));
    else if(arg == "--noise" && a + 1 < argc)
      noise = std::atof(argv[++a]);
    else if(arg == "--seed" && a + 1 < argc)
      seed = unsigned(std::atoi(argv[++a]));
    else if(arg == "--sequential")
      sequential = true;
    else if(arg == "--shapes" && a + 1 < argc)
    {
      shapes.clear();
      std::stringstream list(argv[++a]);
      std::string name;
      while(std::getline(list, name, ','))
        shapes.push_back(LS::sample_shape_from_string(name));
    }
    else
    {
      std::cerr << "usage: shapes_report [-n POINTS] [--noise SIGMA] [--seed S] [--sequential] [--shapes a,b]\n";
      return 2;
    }
  }
  std::printf("%zu points, noise %g, seed %u, %s\n", n, noise, seed, sequential ? "sequential" : "parallel");
  std::printf("| shape | parts | regions 2/3/4/5 | RI after 2/3/4/5 | t0 | t1 | t2 | t3 | t4 | t5 | total (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(LS::Sample_shape shape : shapes)
  {
    const auto cloud = LS::generate_sample_shape<K>(shape, n, seed, noise);
    std::vector<int> labels;
    LS::Segmentation_report report;
    double ri[6] = {0, 0, 0, 0, 0, 0};
    std::size_t regions[6] = {0, 0, 0, 0, 0, 0};
    // Stages 2-4 for their regions and Rand index, then the whole pipeline for the times.
    for(int stage = 2; stage <= 5; ++stage)
    {
      regions[stage] = sequential ? run<CGAL::Sequential_tag>(cloud.points, stage, labels, report)
                                  : run<CGAL::Parallel_if_available_tag>(cloud.points, stage, labels, report);
      ri[stage] = LS::rand_index(labels, cloud.labels);
    }
    CGAL::Real_timer timer;
    timer.start();
    if(sequential)
      run<CGAL::Sequential_tag>(cloud.points, 5, labels, report);
    else
      run<CGAL::Parallel_if_available_tag>(cloud.points, 5, labels, report);
    const double total = timer.time();
    std::printf("| %s | %d | %zu/%zu/%zu/%zu | %.3f/%.3f/%.3f/%.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                LS::to_string(shape).c_str(), cloud.number_of_parts, regions[2], regions[3], regions[4], regions[5],
                ri[2], ri[3], ri[4], ri[5], report.seconds[0], report.seconds[1], report.seconds[2],
                report.seconds[3], report.seconds[4], report.seconds[5], total);
    std::fflush(stdout);
  }
  return 0;
}
