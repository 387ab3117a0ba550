// lcch_segment: segments a point cloud into parts and writes a PLY with an int `label` property
// and a colour per segment, every input point in input order; or segments the faces of a mesh
// with segment_mesh() and writes the mesh with a label and a colour per face.
//
//   lcch_segment INPUT -o OUTPUT.ply [options]      (lcch_segment --help for the options)

#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/segment_mesh.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

namespace {

void usage(std::ostream& out)
{
  out << "usage: lcch_segment INPUT -o OUTPUT.ply [options]\n"
         "Segments INPUT (a point set in PLY, XYZ, PWN or OFF) into parts and writes OUTPUT.ply with\n"
         "every point in input order, an int property `label` (the segment) and a colour per segment.\n"
         "Normals are estimated when the input has none. When the input has an int property `label`\n"
         "(ground truth), its Rand index against the result is printed.\n"
         "An OFF or PLY mesh (a file with faces) is repaired, oriented and triangulated with CGAL's\n"
         "polygon soup functions, its faces are segmented by segment_mesh(), and the mesh is written:\n"
         "OUTPUT.ply with a face property `label` and face colours, or OUTPUT.off with face colours.\n"
         "options:\n"
         "  -o FILE                 output PLY (required; for a mesh input .ply or .off)\n"
         "  -k K                    neighbors per point (default 16)\n"
         "  --last-stage S          stop after stage S (2 clustering, 3 variational merging,\n"
         "                          4 SDF merging, 5 graph cut; default 5) and write its regions\n"
         "  --mesh-samples N        points sampled on a mesh input (default 20000, segment_mesh()'s)\n"
         "  --estimate-normals      estimate normals even if the input has some (not for a mesh)\n"
         "  --viewpoint X,Y,Z       the position a one-sided scan was taken from: estimated normals\n"
         "                          point toward it (default: outward of a closed surface)\n"
         "  --granularity G         how fine the parts are, in [0, 1]: 0.5 (default) the benchmark's\n"
         "                          defaults, lower coarser, higher finer\n"
         "  --option NAME=VALUE     a setting of the stages by its name (repeatable), e.g.\n"
         "                          --option graph_cut.smoothness=2; --list-options lists them\n"
         "  --list-options          print every setting's name and default value, and exit\n"
         "  --simplify N            with more distinct points than N, segment N of them and give\n"
         "                          every point the label of its kept point (default 20000; 0: never)\n"
         "  --simplify-method M     random (default: a fixed pseudo-random subset, each point\n"
         "                          labelled like its nearest kept point) or grid (CGAL's grid\n"
         "                          simplification to at most N cells, labels per cell)\n"
         "  --sequential            run on one thread\n"
         "  --seed S                seed of the mesh sampling (default 1)\n"
         "  -q, --quiet             no progress bar\n"
         "  -h, --help              this help\n"
         "exit status: 0 success, 1 bad input or output error, 2 bad command line\n";
}

double parse_number(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(flag + " expects a number, got '" + text + "'");
  return v;
}

// X,Y,Z: three finite numbers.
Point_set::Point_3 parse_point(const std::string& flag, const std::string& text)
{
  std::array<double, 3> c{};
  std::size_t from = 0;
  for(std::size_t a = 0; a < 3; ++a)
  {
    const std::size_t comma = a < 2 ? text.find(',', from) : text.size();
    if(comma == std::string::npos || (a == 2 && text.find(',', from) != std::string::npos))
      throw std::invalid_argument(flag + " expects X,Y,Z, got '" + text + "'");
    c[a] = parse_number(flag, text.substr(from, comma - from).c_str());
    from = comma + 1;
  }
  return Point_set::Point_3(c[0], c[1], c[2]);
}

// An integer option in [low, high]: a cast of an out-of-range double is undefined behaviour.
long long parse_integer(const std::string& flag, const char* text, double low, double high)
{
  const double v = parse_number(flag, text);
  if(v != std::floor(v) || v < low || v > high)
    throw std::invalid_argument(flag + " expects an integer in [" + std::to_string((long long)low) + ", " +
                                std::to_string((long long)high) + "], got '" + text + "'");
  return (long long)v;
}

// A qualitative palette (Glasbey-like), repeated with a shade for many segments.
std::array<unsigned char, 3> colour(std::size_t s)
{
  static const unsigned char palette[12][3] = {{228, 26, 28},  {55, 126, 184}, {77, 175, 74},  {152, 78, 163},
                                               {255, 127, 0},  {255, 255, 51}, {166, 86, 40},  {247, 129, 191},
                                               {153, 153, 153}, {102, 194, 165}, {141, 160, 203}, {231, 138, 195}};
  const unsigned char* c = palette[s % 12];
  const double shade = 1. - 0.25 * double((s / 12) % 3);
  return {(unsigned char)(c[0] * shade), (unsigned char)(c[1] * shade), (unsigned char)(c[2] * shade)};
}


// What read_mesh() did to the polygon soup on its way to a triangle mesh, so that the user knows.
struct Mesh_repairs
{
  std::size_t faces_read = 0, vertices_read = 0;
  std::size_t faces_removed = 0;       // by repair_polygon_soup(): fewer than 3 distinct vertices, or duplicates
  std::size_t vertices_removed = 0;    // merged duplicates and isolated vertices
  bool manifold = true;                // what orient_polygon_soup() returned
  std::size_t vertices_duplicated = 0; // by orient_polygon_soup(), to make a non-manifold soup a mesh
  std::size_t faces_triangulated = 0;  // faces of more than 3 vertices
};

// Reads a mesh by CGAL's polygon-soup route, which takes what a plain mesh reader rejects: the
// soup is repaired (duplicate points merged, faces of fewer than 3 distinct vertices and
// duplicate faces removed, isolated vertices dropped), oriented consistently (non-manifold
// vertices and edges duplicated when it cannot be), made a Surface_mesh, and its faces that are
// not triangles are triangulated. Throws Invalid_input_error naming the problem.
Mesh_repairs read_mesh(const std::string& filename, Mesh& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool ok = false;
  try
  {
    ok = CGAL::IO::read_polygon_soup(filename, points, polygons);
  }
  catch(const std::exception& e)
  {
    throw LS::Invalid_input_error("cannot read the faces of '" + filename + "': " + e.what());
  }
  if(!ok)
    throw LS::Invalid_input_error("cannot read the faces of '" + filename + "' as a polygon soup");
  Mesh_repairs r;
  r.faces_read = polygons.size();
  r.vertices_read = points.size();
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw LS::Invalid_input_error("'" + filename + "': face " + std::to_string(f) + " refers to vertex " +
                                      std::to_string(v) + ", but the file has " + std::to_string(points.size()) +
                                      " vertices");
  PMP::repair_polygon_soup(points, polygons);
  r.faces_removed = r.faces_read - polygons.size();
  r.vertices_removed = r.vertices_read - points.size();
  if(polygons.empty())
    throw LS::Invalid_input_error("'" + filename + "': no face is left after repairing the polygon soup: each of its " +
                                  std::to_string(r.faces_read) + " faces has fewer than 3 distinct vertices");
  const std::size_t before = points.size();
  r.manifold = PMP::orient_polygon_soup(points, polygons);
  r.vertices_duplicated = points.size() - before;
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw LS::Invalid_input_error("cannot make a polygon mesh of the faces of '" + filename +
                                  "': CGAL's orient_polygon_soup() could not make the soup manifold");
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  for(Mesh::Face_index f : faces(mesh))
    r.faces_triangulated += CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size() != 3 ? 1 : 0;
  if(r.faces_triangulated > 0 && !PMP::triangulate_faces(mesh))
    throw LS::Invalid_input_error("cannot triangulate the faces of '" + filename + "' that are not triangles");
  // segment_mesh() samples the normals on the side the faces' order gives: a closed mesh is turned
  // outward (orient() needs it closed); an open one keeps the orientation of orient_polygon_soup().
  if(CGAL::is_closed(mesh))
    PMP::orient(mesh);
  return r;
}

// Writes the mesh with its face property `f:label` and a face colour per segment (the palette of
// the points), as PLY (binary; the properties `label`, `red`, `green`, `blue` of each face) or
// as OFF (a colour after each face) by the extension of `output`.
bool write_labelled_mesh(const std::string& output, Mesh& mesh, Mesh::Property_map<Mesh::Face_index, int> label)
{
  auto color = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(Mesh::Face_index f : faces(mesh))
  {
    const auto c = colour(std::size_t(label[f]));
    color[f] = CGAL::IO::Color(c[0], c[1], c[2]);
  }
  std::ofstream out(output, std::ios::binary);
  if(!out)
    return false;
  bool ok = false;
  if(LS::internal::lower_extension(output) == "ply")
  {
    CGAL::IO::set_binary_mode(out);
    ok = CGAL::IO::write_PLY(out, mesh, "segmented by lcch_segment: face property label");
  }
  else
    ok = CGAL::IO::write_OFF(out, mesh, CGAL::parameters::stream_precision(17));
  out.close();
  return ok && out.good();
}

// lcch_segment on a mesh: segment_mesh() labels its faces, and the mesh is written.
template <typename NamedParameters>
int segment_mesh_file(const std::string& input, const std::string& output, bool sequential, bool force_normals,
                      bool show_progress, const NamedParameters& np)
{
  const std::string ext = LS::internal::lower_extension(output);
  if(ext != "ply" && ext != "off")
    throw LS::Invalid_input_error("the input '" + input + "' is a mesh, written as .ply or .off: cannot write '" +
                                  output + "'");
  Mesh mesh;
  const Mesh_repairs r = read_mesh(input, mesh);
  std::cout << "read a mesh of " << r.faces_read << " faces and " << r.vertices_read << " vertices from " << input
            << "\n";
  if(r.faces_removed > 0)
    std::cerr << "lcch_segment: note: " << r.faces_removed
              << " faces removed by CGAL's repair_polygon_soup() (fewer than 3 distinct vertices, or duplicates)\n";
  if(r.vertices_removed > 0)
    std::cerr << "lcch_segment: note: " << r.vertices_removed << " vertices merged with a duplicate or isolated, ignored\n";
  if(!r.manifold)
    std::cerr << "lcch_segment: warning: the faces of '" << input << "' are not a manifold surface (an edge of more "
              << "than two faces, a pinched vertex, or faces that cannot be oriented consistently): CGAL's "
              << "orient_polygon_soup() duplicated " << r.vertices_duplicated
              << " vertices to make them a polygon mesh, which is segmented\n";
  if(r.faces_triangulated > 0)
    std::cerr << "lcch_segment: note: " << r.faces_triangulated
              << " faces that are not triangles triangulated by CGAL's triangulate_faces()\n";
  if(force_normals)
    std::cerr << "lcch_segment: note: --estimate-normals ignored: the normals of a mesh's samples are always "
                 "estimated\n";
  auto label = mesh.add_property_map<Mesh::Face_index, int>("f:label", -1).first;
  CGAL::Real_timer timer;
  timer.start();
  const std::size_t K = sequential ? LS::segment_mesh<CGAL::Sequential_tag>(mesh, label, np)
                                   : LS::segment_mesh<CGAL::Parallel_if_available_tag>(mesh, label, np);
  if(show_progress)
    std::fprintf(stderr, "\n");
  std::cout << "segments: " << K << " on " << mesh.number_of_faces() << " triangles\n";
  std::cout << "total: " << timer.time() << " s\n";
  if(!write_labelled_mesh(output, mesh, label))
  {
    std::cerr << "lcch_segment: cannot write '" << output << "'\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << mesh.number_of_faces() << " labelled faces to " << output << "\n";
  return EXIT_SUCCESS;
}

} // namespace

// The command line, read.
struct Command_line
{
  std::string input, output;
  int k = 16, last_stage = 5;
  std::size_t mesh_samples = 20000;
  unsigned int seed = 1;
  double granularity = 0.5;
  int simplification_size = int(LS::default_simplification_size);
  LS::Segmentation_options options;
  bool force_normals = false, sequential = false, quiet = false;
  std::optional<Point_set::Point_3> viewpoint;
  bool answered = false; // --help or --list-options: printed, nothing to segment
};

// Throws std::invalid_argument naming what is wrong with the command line.
Command_line parse_command_line(int argc, char** argv)
{
  Command_line c;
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
      c.answered = true;
      return c;
    }
    else if(arg == "-o")
      c.output = value();
    else if(arg == "-k")
      c.k = int(parse_integer(arg, value(), -1e9, 1e9));
    else if(arg == "--last-stage")
      c.last_stage = int(parse_integer(arg, value(), -1e9, 1e9));
    else if(arg == "--mesh-samples")
      c.mesh_samples = std::size_t(parse_integer(arg, value(), 1., 1e9));
    else if(arg == "--granularity")
      c.granularity = parse_number(arg, value());
    else if(arg == "--option")
    {
      const std::string assignment = value();
      const std::size_t equal = assignment.find('=');
      if(equal == std::string::npos || equal == 0)
        throw std::invalid_argument("--option expects NAME=VALUE, got '" + assignment + "'");
      LS::set_option(c.options, assignment.substr(0, equal), assignment.substr(equal + 1)); // names the problem
    }
    else if(arg == "--list-options")
    {
      for(const std::string& name : LS::option_names())
        std::cout << name << " = " << LS::option_value(c.options, name) << "\n";
      c.answered = true;
      return c;
    }
    else if(arg == "--simplify")
      c.simplification_size = int(parse_number(arg, value()));
    else if(arg == "--simplify-method")
      c.options.simplification_method = LS::simplification_method_from_string(value()); // the error lists the names
    else if(arg == "--seed")
      c.seed = (unsigned int)(parse_integer(arg, value(), 0., 4294967295.));
    else if(arg == "--viewpoint")
      c.viewpoint = parse_point(arg, value());
    else if(arg == "--estimate-normals")
      c.force_normals = true;
    else if(arg == "--sequential")
      c.sequential = true;
    else if(arg == "-q" || arg == "--quiet")
      c.quiet = true;
    else if(!arg.empty() && arg[0] == '-')
      throw std::invalid_argument("unknown option " + arg);
    else if(c.input.empty())
      c.input = arg;
    else
      throw std::invalid_argument("more than one input given: " + arg);
  }
  if(c.input.empty())
    throw std::invalid_argument("no input file given");
  if(c.output.empty())
    throw std::invalid_argument("no output file given (-o OUTPUT.ply)");
  if(c.last_stage < 2 || c.last_stage > 5)
    throw std::invalid_argument("--last-stage expects 2, 3, 4 or 5");
  if(c.mesh_samples < 1)
    throw std::invalid_argument("--mesh-samples expects a positive count");
  return c;
}

// What the segmentation of a point set did, on stdout.
void print_report(const LS::Segmentation_report& report, const LS::Segmentation_options& options, std::size_t K,
                  int last_stage, double seconds)
{
  std::cout << "segments: " << K << " (after stage " << last_stage << ")"
            << (report.normals_estimated ? ", normals estimated from " + std::to_string(report.normal_neighbors) + " neighbors"
                                         : std::string(", normals from the input"))
            << "\n";
  std::cout << "noise: " << report.noise_level << " of the point spacing (RMS distance to local planes; "
            << report.lower_quartile_noise_level << " at the lower quartile)";
  if(report.smoothed)
    std::cout << ", smoothed in " << report.smoothing_passes << (report.smoothing_passes > 1 ? " passes" : " pass")
              << " to " << report.smoothed_noise_level;
  std::cout << "\n";
  if(report.distinct_points < report.input_points)
    std::cout << "exact duplicates: " << report.input_points - report.distinct_points
              << " points share the label of their first occurrence\n";
  if(report.stray_points > 0)
    std::cout << "stray points: " << report.stray_points
              << " set apart; each takes the label of its nearest point that is not stray\n";
  const std::size_t kept = report.working_points + report.stray_points;
  if(kept < report.distinct_points)
  {
    if(options.simplification_method == LS::Simplification_method::grid)
      std::cout << "grid simplification: " << report.distinct_points << " -> " << kept
                << " points (cell " << report.simplification_cell_size << ", " << report.simplification_seconds
                << " s); every point takes the label of its cell's point\n";
    else
      std::cout << "random simplification: " << report.distinct_points << " -> " << kept
                << " points (" << report.simplification_seconds
                << " s); every point takes the label of its nearest kept point\n";
  }
  for(int s = 0; s <= last_stage; ++s)
  {
    std::cout << "  stage " << s << " " << LS::Segmentation_report::stage_names[std::size_t(s)] << ": "
              << report.seconds[std::size_t(s)] << " s";
    if(s >= 2)
      std::cout << ", " << report.regions[std::size_t(s)] << " regions";
    std::cout << "\n";
  }
  std::cout << "total: " << seconds << " s\n";
}

// Writes the points with their segment as the property `label` and a colour per segment
// (binary PLY).
bool write_labelled_points(const std::string& output, Point_set& points, Point_set::Property_map<int> label)
{
  auto out_label = points.add_property_map<int>("label", -1).first;
  auto red = points.add_property_map<unsigned char>("red", 0).first;
  auto green = points.add_property_map<unsigned char>("green", 0).first;
  auto blue = points.add_property_map<unsigned char>("blue", 0).first;
  for(auto idx : points)
  {
    out_label[idx] = label[idx];
    const auto c = colour(std::size_t(label[idx]));
    red[idx] = c[0];
    green[idx] = c[1];
    blue[idx] = c[2];
  }
  points.remove_property_map(label);
  if(!CGAL::IO::write_PLY(output, points, CGAL::parameters::use_binary_mode(true)))
  {
    std::cerr << "lcch_segment: cannot write '" << output << "'\n";
    return false;
  }
  std::cout << "wrote " << points.size() << " labelled points to " << output << "\n";
  return true;
}

int main(int argc, char** argv)
{
  Command_line c;
  try
  {
    c = parse_command_line(argc, argv);
    if(c.answered)
      return EXIT_SUCCESS;
  }
  catch(const std::invalid_argument& e)
  {
    std::cerr << "lcch_segment: " << e.what() << "\n\n";
    usage(std::cerr);
    return 2;
  }

  try
  {
    Point_set points;
    // read_point_set() checks the file first (a PLY with integer coordinates would crash CGAL's
    // mesh reader), so it runs before the probe for faces.
    LS::read_point_set(c.input, points);
    // A file whose header declares faces is a mesh, even when CGAL cannot read them: read_mesh()
    // then names the problem instead of the file being segmented as points.
    const bool mesh_input = LS::internal::declares_faces(c.input);
    if(!mesh_input)
      std::cout << "read " << points.size() << " points from " << c.input << "\n";
    if(c.force_normals && points.has_normal_map())
      points.remove_normal_map();
    auto truth = points.property_map<int>("label");

    const bool show_progress = !c.quiet && isatty(STDERR_FILENO);
    std::function<bool(double)> progress = [&](double t) {
      if(show_progress)
      {
        const int width = 40, done = int(t * width + 0.5);
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%", done, "########################################",
                     width - done, "", int(t * 100. + 0.5));
        std::fflush(stderr);
      }
      return true;
    };

    LS::Segmentation_report report;
    const auto np = LP::combine(LP::callback(progress), LP::number_of_neighbors(c.k),
                                LP::last_stage(c.last_stage), LP::segmentation_report(&report), LP::segmentation_options(c.options),
                                LP::granularity(c.granularity), LP::simplification_size(c.simplification_size),
                                LP::viewpoint(c.viewpoint));
    if(mesh_input)
      return segment_mesh_file(c.input, c.output, c.sequential, c.force_normals, show_progress,
                               LP::combine(np, LP::number_of_samples(c.mesh_samples), LP::random_seed(c.seed)));
    auto label = points.add_property_map<int>("segment", -1).first;
    CGAL::Real_timer timer;
    timer.start();
    const std::size_t K = c.sequential ? LS::segment_point_set<CGAL::Sequential_tag>(points, label, np)
                                       : LS::segment_point_set<CGAL::Parallel_if_available_tag>(points, label, np);
    if(show_progress)
      std::fprintf(stderr, "\n");
    print_report(report, c.options, K, c.last_stage, timer.time());

    if(truth.second)
    {
      std::vector<int> a, b;
      for(auto idx : points)
      {
        a.push_back(truth.first[idx]);
        b.push_back(label[idx]);
      }
      std::cout << "Rand index against the input's label property: " << LS::rand_index(a, b) << "\n";
      points.remove_property_map(truth.first);
    }

    if(!write_labelled_points(c.output, points, label))
      return EXIT_FAILURE;
  }
  catch(const LS::Invalid_input_error& e)
  {
    std::cerr << "lcch_segment: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
