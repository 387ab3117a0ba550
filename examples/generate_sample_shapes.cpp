// Writes the sample shapes of CGAL/LCCH_segmentation/sample_shapes.h as PLY point clouds with
// normals and the ground-truth part of every point in an int property named "label": sampled
// uniformly on the surface (generate_sample_shape()), or scanned from viewpoints with a virtual
// depth camera (scan_sample_shape()).
//
//   generate_sample_shapes SHAPE|all [-n N] [--noise X] [--seed S] [--ascii] [-o OUT.ply|-d DIR]
//   generate_sample_shapes SHAPE|all --scan-from X,Y,Z [--scan-from X,Y,Z ...] [--scan-resolution N]
//                          [--scan-noise X] [--seed S] [--ascii] [-o OUT.ply|-d DIR]

#include <CGAL/LCCH_segmentation/sample_shapes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3>;

namespace {

const char* const program = "generate_sample_shapes";

void print_usage(std::ostream& os)
{
  std::string names;
  for(LS::Sample_shape shape : LS::all_sample_shapes())
    names += " " + LS::to_string(shape);
  os << "Usage: " << program << " SHAPE|all [-n N] [--noise X] [--seed S] [--ascii] [-o OUT.ply|-d DIR]\n"
     << "       " << program << " SHAPE|all --scan-from X,Y,Z [--scan-from X,Y,Z ...] [--scan-resolution N]\n"
     << "                              [--scan-noise X] [--seed S] [--ascii] [-o OUT.ply|-d DIR]\n"
     << "\n"
     << "Samples N points uniformly by area on a solid with known parts, or scans it from one or\n"
     << "more viewpoints with a virtual depth camera (occlusion, noise along the rays, density\n"
     << "falling with distance and grazing angle), and writes a PLY file with the properties\n"
     << "x y z nx ny nz (exact outward normals) and int label (the ground-truth part of each point).\n"
     << "\n"
     << "  SHAPE        one of:" << names << "\n"
     << "  all          every shape, one file DIR/SHAPE.ply each\n"
     << "  -n N         number of points, at most 100000000 (default 20000)\n"
     << "  --noise X    standard deviation of a displacement along the normal, as a fraction of\n"
     << "               the bounding-box diagonal (default 0)\n"
     << "  --scan-from X,Y,Z\n"
     << "               scan from the viewpoint (X, Y, Z) instead of sampling; repeat the option\n"
     << "               for several viewpoints (their scans are concatenated). Each must lie\n"
     << "               outside the sphere circumscribing the shape's bounding box\n"
     << "  --scan-resolution N\n"
     << "               rays per side of each viewpoint's image, 1 to 10000 (default 128)\n"
     << "  --scan-noise X\n"
     << "               standard deviation of a displacement along the ray, as a fraction of\n"
     << "               the bounding-box diagonal (default 0)\n"
     << "  --seed S     seed of the random numbers, an unsigned 32-bit integer (default 1)\n"
     << "  --ascii      write ASCII PLY (default: binary little-endian)\n"
     << "  -o OUT.ply   output file of a single shape (default: SHAPE.ply in DIR)\n"
     << "  -d DIR       output directory, created if missing (default: .)\n"
     << "  -h, --help   print this help and exit\n";
}

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

unsigned long long parse_unsigned(const std::string& option, const std::string& text, unsigned long long max)
{
  std::size_t end = 0;
  unsigned long long value = 0;
  try
  {
    if(text.empty() || text[0] == '-' || text[0] == '+')
      throw std::invalid_argument(text);
    value = std::stoull(text, &end);
  }
  catch(const std::exception&)
  {
    end = 0;
  }
  if(end == 0 || end != text.size() || value > max)
    throw Usage_error(option + " expects an integer in [0, " + std::to_string(max) + "], got \"" + text + "\"");
  return value;
}

// A finite number that is all of `text`, or nothing.
bool parse_double(const std::string& text, double& value)
{
  std::size_t end = 0;
  try
  {
    value = std::stod(text, &end);
  }
  catch(const std::exception&)
  {
    return false;
  }
  return end != 0 && end == text.size() && std::isfinite(value);
}

double parse_noise(const std::string& option, const std::string& text)
{
  double value = -1.;
  if(!parse_double(text, value) || value < 0.)
    throw Usage_error(option + " expects a finite non-negative number, got \"" + text + "\"");
  return value;
}

Kernel::Point_3 parse_viewpoint(const std::string& text)
{
  std::vector<std::string> fields(1);
  for(const char c : text)
    if(c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  std::array<double, 3> c;
  if(fields.size() != 3 || !parse_double(fields[0], c[0]) || !parse_double(fields[1], c[1]) ||
     !parse_double(fields[2], c[2]))
    throw Usage_error("--scan-from expects three finite numbers X,Y,Z, got \"" + text + "\"");
  return Kernel::Point_3(c[0], c[1], c[2]);
}

std::string number_text(double x)
{
  std::ostringstream text;
  text.precision(17);
  text << x;
  return text.str();
}

bool write_cloud(const std::string& path, const LS::Labeled_point_cloud<Kernel>& cloud, bool ascii,
                 const std::string& comments)
{
  Point_set point_set(true); // with normals
  Point_set::Property_map<int> label = point_set.add_property_map<int>("label", -1).first;
  point_set.reserve(cloud.points.size());
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const Point_set::iterator it = point_set.insert(cloud.points[i], cloud.normals[i]);
    label[*it] = cloud.labels[i];
  }
  std::ofstream os(path, ascii ? std::ios::out : std::ios::out | std::ios::binary);
  if(!os)
    return false;
  if(ascii)
    CGAL::IO::set_ascii_mode(os);
  else
    CGAL::IO::set_binary_mode(os);
  return CGAL::IO::write_PLY(os, point_set, comments, CGAL::parameters::stream_precision(17)) && os.good();
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<LS::Sample_shape> shapes;
  std::size_t number_of_points = 20000;
  unsigned int seed = 1;
  double noise = 0.;
  LS::Scan_options<Kernel> scan;
  std::vector<std::string> viewpoint_texts; // as given, for the file's comments
  bool ascii = false, sampling_option = false, scan_option = false;
  std::string output, directory;
  try
  {
    std::string shape_argument;
    for(int i = 1; i < argc; ++i)
    {
      const std::string argument = argv[i];
      const auto value = [&]() -> std::string {
        if(i + 1 >= argc)
          throw Usage_error(argument + " expects a value");
        return argv[++i];
      };
      if(argument == "-h" || argument == "--help")
      {
        print_usage(std::cout);
        return EXIT_SUCCESS;
      }
      else if(argument == "-n")
      {
        number_of_points = std::size_t(parse_unsigned("-n", value(), 100000000ull));
        sampling_option = true;
      }
      else if(argument == "--noise")
      {
        noise = parse_noise("--noise", value());
        sampling_option = true;
      }
      else if(argument == "--scan-from")
      {
        viewpoint_texts.push_back(value());
        scan.viewpoints.push_back(parse_viewpoint(viewpoint_texts.back()));
      }
      else if(argument == "--scan-resolution")
      {
        scan.resolution = std::size_t(parse_unsigned("--scan-resolution", value(), 10000ull));
        if(scan.resolution == 0)
          throw Usage_error("--scan-resolution expects an integer in [1, 10000], got 0");
        scan_option = true;
      }
      else if(argument == "--scan-noise")
      {
        scan.noise = parse_noise("--scan-noise", value());
        scan_option = true;
      }
      else if(argument == "--seed")
        seed = static_cast<unsigned int>(parse_unsigned("--seed", value(), 4294967295ull));
      else if(argument == "--ascii")
        ascii = true;
      else if(argument == "-o")
        output = value();
      else if(argument == "-d")
        directory = value();
      else if(!argument.empty() && argument[0] == '-')
        throw Usage_error("unknown option \"" + argument + "\"");
      else if(!shape_argument.empty())
        throw Usage_error("more than one shape given (\"" + shape_argument + "\", \"" + argument + "\")");
      else
        shape_argument = argument;
    }
    if(shape_argument.empty())
      throw Usage_error("no shape given");
    if(scan_option && scan.viewpoints.empty())
      throw Usage_error("--scan-resolution and --scan-noise need at least one --scan-from");
    if(sampling_option && !scan.viewpoints.empty())
      throw Usage_error("-n and --noise are for sampling; a scan (--scan-from) takes --scan-resolution and "
                        "--scan-noise");
    if(shape_argument == "all")
      shapes = LS::all_sample_shapes();
    else
    {
      try
      {
        shapes.push_back(LS::sample_shape_from_string(shape_argument));
      }
      catch(const std::invalid_argument& e)
      {
        throw Usage_error(e.what());
      }
    }
    if(!output.empty() && !directory.empty())
      throw Usage_error("-o and -d exclude each other");
    if(!output.empty() && shapes.size() > 1)
      throw Usage_error("-o names one file; use -d DIR with \"all\"");
  }
  catch(const Usage_error& e)
  {
    std::cerr << program << ": error: " << e.what() << "\n"
              << "Try '" << program << " --help'.\n";
    return 2;
  }

  if(directory.empty())
    directory = ".";
  if(output.empty())
  {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if(error)
    {
      std::cerr << program << ": error: cannot create directory " << directory << ": " << error.message() << "\n";
      return EXIT_FAILURE;
    }
  }

  for(LS::Sample_shape shape : shapes)
  {
    const std::string name = LS::to_string(shape);
    const std::string path = output.empty() ? (std::filesystem::path(directory) / (name + ".ply")).string() : output;
    LS::Labeled_point_cloud<Kernel> cloud;
    try
    {
      if(scan.viewpoints.empty())
        cloud = LS::generate_sample_shape<Kernel>(shape, number_of_points, seed, noise);
      else
        cloud = LS::scan_sample_shape(shape, scan, seed);
    }
    catch(const std::exception& e) // a viewpoint inside the shape, std::bad_alloc, ...
    {
      std::cerr << program << ": error: " << name << ": " << e.what() << "\n";
      return EXIT_FAILURE;
    }
    // The comments record how to make the file again.
    std::string comments = std::string("generated by ") + program + " " + name;
    if(scan.viewpoints.empty())
    {
      comments += " -n " + std::to_string(number_of_points) + " --seed " + std::to_string(seed);
      if(noise > 0.)
        comments += " --noise " + number_text(noise);
    }
    else
    {
      for(const std::string& viewpoint : viewpoint_texts)
        comments += " --scan-from " + viewpoint;
      comments += " --scan-resolution " + std::to_string(scan.resolution);
      if(scan.noise > 0.)
        comments += " --scan-noise " + number_text(scan.noise);
      comments += " --seed " + std::to_string(seed);
    }
    comments += "\nlabel: ground-truth part of the point, 0 to " + std::to_string(cloud.number_of_parts - 1);
    if(!write_cloud(path, cloud, ascii, comments))
    {
      std::cerr << program << ": error: cannot write " << path << "\n";
      return EXIT_FAILURE;
    }
    std::cout << path << ": " << cloud.points.size() << " points, " << cloud.number_of_parts << " parts\n";
  }
  return EXIT_SUCCESS;
}
