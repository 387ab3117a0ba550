// Writes the sample shapes of CGAL/LCCH_segmentation/sample_shapes.h as PLY point clouds with
// normals and the ground-truth part of every point in an int property named "label".
//
//   generate_sample_shapes SHAPE|all [-n N] [--seed S] [--noise X] [--ascii] [-o OUT.ply|-d DIR]

#include <CGAL/LCCH_segmentation/sample_shapes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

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
  os << "Usage: " << program << " SHAPE|all [-n N] [--seed S] [--noise X] [--ascii] [-o OUT.ply|-d DIR]\n"
     << "\n"
     << "Samples N points uniformly by area on a solid with known parts and writes a PLY file\n"
     << "with the properties x y z nx ny nz (exact outward normals) and int label (the\n"
     << "ground-truth part of each point).\n"
     << "\n"
     << "  SHAPE        one of:" << names << "\n"
     << "  all          every shape, one file DIR/SHAPE.ply each\n"
     << "  -n N         number of points, at most 100000000 (default 20000)\n"
     << "  --seed S     seed of the random numbers, an unsigned 32-bit integer (default 1)\n"
     << "  --noise X    standard deviation of a displacement along the normal, as a fraction of\n"
     << "               the bounding-box diagonal (default 0)\n"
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

double parse_noise(const std::string& text)
{
  std::size_t end = 0;
  double value = -1.;
  try
  {
    value = std::stod(text, &end);
  }
  catch(const std::exception&)
  {
    end = 0;
  }
  if(end == 0 || end != text.size() || !std::isfinite(value) || value < 0.)
    throw Usage_error("--noise expects a finite non-negative number, got \"" + text + "\"");
  return value;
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
  bool ascii = false;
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
        number_of_points = std::size_t(parse_unsigned("-n", value(), 100000000ull));
      else if(argument == "--seed")
        seed = static_cast<unsigned int>(parse_unsigned("--seed", value(), 4294967295ull));
      else if(argument == "--noise")
        noise = parse_noise(value());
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
      cloud = LS::generate_sample_shape<Kernel>(shape, number_of_points, seed, noise);
    }
    catch(const std::exception& e) // e.g. std::bad_alloc
    {
      std::cerr << program << ": error: " << name << ": " << e.what() << "\n";
      return EXIT_FAILURE;
    }
    // The comments record how to make the file again.
    std::string comments = std::string("generated by ") + program + " " + name + " -n " +
                           std::to_string(number_of_points) + " --seed " + std::to_string(seed);
    if(noise > 0.)
    {
      std::ostringstream noise_text;
      noise_text.precision(17);
      noise_text << noise;
      comments += " --noise " + noise_text.str();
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
