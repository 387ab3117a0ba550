// lcch_features: computes the local concave-convex histograms (stages 0 and 1) of a point set
// and writes them as PLY properties, with a colour per dominant relation class, so that the
// features can be looked at in MeshLab or CloudCompare.
//
//   lcch_features INPUT [-o OUTPUT.ply] [-k K] [--planar T] [--convex T] [--concave T]
//                 [--normalization none|mean_spacing|reference_density] [--estimate-normals]

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/segmentation_options.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Real_timer.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

namespace {

void usage(std::ostream& out)
{
  out << "usage: lcch_features INPUT [-o OUTPUT.ply] [options]\n"
         "Computes the local concave-convex histogram of every point of INPUT (PLY, XYZ, OFF or PWN)\n"
         "and writes a PLY with the five class shares as properties share_planar, share_weak_convex,\n"
         "share_convex, share_weak_concave, share_concave, a saddle flag, and a colour per dominant class:\n"
         "planar grey, weak convex light blue, convex blue, weak concave orange, concave red.\n"
         "options:\n"
         "  -o FILE               output PLY (default: INPUT with suffix _features.ply)\n"
         "  -k K                  neighbors per point (default 16)\n"
         "  --planar T            planar threshold (default 0.05)\n"
         "  --convex T            convex threshold (default 0.15)\n"
         "  --concave T           concave threshold (default -0.15)\n"
         "  --normalization M     none (default), mean_spacing or reference_density (the\n"
         "                        values of a 5000-point sampling of the same surface)\n"
         "  --estimate-normals    estimate normals even if the input has some\n"
         "  -h, --help            this help\n";
}

double parse_number(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(flag + " expects a number, got '" + text + "'");
  return v;
}

} // namespace

int main(int argc, char** argv)
{
  std::string input, output;
  int k = 16;
  double planar = 0.05, convex = 0.15, concave = -0.15;
  LS::Relation_normalization normalization = LS::Relation_normalization::none;
  bool force_normals = false;
  try
  {
    for(int a = 1; a < argc; ++a)
    {
      const std::string arg = argv[a];
      const auto value = [&]() -> const char* {
        if(a + 1 >= argc)
          throw std::invalid_argument(arg + " needs a value");
        return argv[++a];
      };
      if(arg == "-h" || arg == "--help")
      {
        usage(std::cout);
        return EXIT_SUCCESS;
      }
      else if(arg == "-o")
        output = value();
      else if(arg == "-k")
        k = int(parse_number(arg, value()));
      else if(arg == "--planar")
        planar = parse_number(arg, value());
      else if(arg == "--convex")
        convex = parse_number(arg, value());
      else if(arg == "--concave")
        concave = parse_number(arg, value());
      else if(arg == "--normalization")
        normalization = LS::relation_normalization_from_string(value()); // the error lists the names
      else if(arg == "--estimate-normals")
        force_normals = true;
      else if(!arg.empty() && arg[0] == '-')
        throw std::invalid_argument("unknown option " + arg);
      else if(input.empty())
        input = arg;
      else
        throw std::invalid_argument("more than one input given: " + arg);
    }
    if(input.empty())
      throw std::invalid_argument("no input file given");
  }
  catch(const std::invalid_argument& e)
  {
    std::cerr << "lcch_features: " << e.what() << "\n\n";
    usage(std::cerr);
    return 2;
  }
  if(output.empty())
  {
    const std::size_t dot = input.find_last_of('.');
    output = (dot == std::string::npos ? input : input.substr(0, dot)) + "_features.ply";
  }

  try
  {
    Point_set points;
    LS::read_point_set(input, points);
    std::cout << "read " << points.size() << " points from " << input << "\n";

    LS::Segmentation_options options;
    options.features.thresholds.planar = planar;
    options.features.thresholds.convex = convex;
    options.features.thresholds.concave = concave;
    options.features.normalization = normalization;
    const auto np = LP::combine(LP::number_of_neighbors(k), LP::segmentation_options(options));
    CGAL::Real_timer timer;
    timer.start();
    if(force_normals || !points.has_normal_map())
    {
      LS::estimate_normals(points, np);
      std::cout << "estimated normals in " << timer.time() << " s\n";
    }
    timer.reset();
    const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(points, np);
    std::cout << "neighborhood graph: " << graph.number_of_edges() << " edges, k = " << k << ", in "
              << timer.time() << " s\n";
    timer.reset();
    const LS::Concave_convex_features features = LS::compute_concave_convex_features(points, graph, np);
    std::cout << "concave-convex histograms in " << timer.time() << " s\n";

    const std::array<const char*, 5> names = {"share_planar", "share_weak_convex", "share_convex",
                                              "share_weak_concave", "share_concave"};
    const std::array<std::array<unsigned char, 3>, 6> colours = {{{190, 190, 190},
                                                                  {140, 190, 240},
                                                                  {30, 90, 220},
                                                                  {250, 170, 60},
                                                                  {220, 30, 30},
                                                                  {0, 0, 0}}};
    std::array<Point_set::Property_map<float>, 5> shares;
    for(std::size_t c = 0; c < 5; ++c)
      shares[c] = points.add_property_map<float>(names[c], 0.f).first;
    auto saddle = points.add_property_map<unsigned char>("saddle", 0).first;
    auto red = points.add_property_map<unsigned char>("red", 0).first;
    auto green = points.add_property_map<unsigned char>("green", 0).first;
    auto blue = points.add_property_map<unsigned char>("blue", 0).first;
    std::array<std::size_t, 6> dominant{};
    std::size_t saddle_count = 0;
    // Saddle feature points as the pipeline's stage 2 finds them.
    const LS::Semantic_clustering_options clustering;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const Point_set::Index idx = *(points.begin() + std::ptrdiff_t(i));
      for(std::size_t c = 0; c < 5; ++c)
        shares[c][idx] = features.histogram(i)[c];
      const std::size_t d = std::size_t(features.dominant_class(i));
      ++dominant[d];
      red[idx] = colours[d][0];
      green[idx] = colours[d][1];
      blue[idx] = colours[d][2];
      saddle[idx] = LS::is_saddle_feature_point(features, i, clustering.saddle_concave_share,
                                                clustering.saddle_planar_share) ? 1 : 0;
      saddle_count += saddle[idx];
    }
    std::cout << "dominant classes:";
    for(std::size_t c = 0; c < 6; ++c)
      std::cout << " " << LS::to_string(LS::Relation_class(c)) << " " << dominant[c];
    std::cout << "\nsaddle feature points: " << saddle_count << "\n";

    if(!CGAL::IO::write_PLY(output, points, CGAL::parameters::use_binary_mode(true)))
    {
      std::cerr << "lcch_features: cannot write '" << output << "'\n";
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << output << "\n";
  }
  catch(const LS::Invalid_input_error& e)
  {
    std::cerr << "lcch_features: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
