// lcch_render: draws a labelled point set (PLY) or a labelled mesh (PLY or OFF with faces) to a
// PNG, several views side by side, so that a segmentation (or a ground truth) can be looked at
// without a display.
//
//   lcch_render INPUT.ply -o OUT.png [--label-property NAME] [--views N] [--size W]
//
// The points are coloured by an integer property (`label` by default; negative = grey) and
// shaded from their normals when the file has some (nx, ny, nz), by depth otherwise. The faces
// of a mesh are coloured by an integer face property (PLY) or by their colours (OFF: a segment
// per distinct colour), flat shaded. The renderer is examples/render/render_png.h.

#include "render/render_png.h"

#include <CGAL/LCCH_segmentation/io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

void usage(std::ostream& out)
{
  out << "usage: lcch_render INPUT.ply -o OUT.png [options]\n"
         "Draws the point set INPUT.ply to OUT.png, several views side by side (orthographic, z up),\n"
         "each point coloured by its label (an integer PLY property; negative or absent = grey) and\n"
         "shaded from its normal (nx, ny, nz) when the file has normals, by depth otherwise.\n"
         "A PLY or OFF file that declares faces (as lcch_segment writes for a mesh) is drawn as a\n"
         "mesh: each face coloured by its label (an integer PLY face property) or, for OFF, by its\n"
         "colour (a segment per distinct colour), flat shaded.\n"
         "options:\n"
         "  -o FILE                 output PNG (required)\n"
         "  --label-property NAME   property holding the labels (default `label`; when the default is\n"
         "                          absent the points are drawn grey, a NAME given explicitly must exist)\n"
         "  --views N               number of views, 1 to 6: front, side, three-quarter from above, top,\n"
         "                          back, three-quarter back from above (default 3)\n"
         "  --size W                width and height of one view in pixels, 16 to 2048 (default 400)\n"
         "  --title TEXT            title above the views (default: the file name and counts)\n"
         "  --no-title              neither title nor legend\n"
         "  --no-legend             no colour swatches of the labels\n"
         "  --up AXIS               up axis: x, y or z (default z)\n"
         "  --no-outline            no dark line along silhouettes and depth jumps\n"
         "  -h, --help              this help\n"
         "exit status: 0 success, 1 bad input or output error, 2 bad command line\n";
}

struct Usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

long parse_integer(const std::string& flag, const std::string& text, long lo, long hi)
{
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if(text.empty() || end == text.c_str() || *end != '\0' || v < lo || v > hi)
    throw Usage_error(flag + " expects an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                      ", got '" + text + "'");
  return v;
}

std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool has_ply_extension(const std::string& path)
{
  const std::string name = base_name(path);
  const std::size_t dot = name.find_last_of('.');
  if(dot == std::string::npos)
    return false;
  std::string ext = name.substr(dot + 1);
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == "ply";
}

// Copies the property `name` into `labels` if `find(T())` finds it with type T (a pair of the
// map and whether it exists, as Point_set_3 and Surface_mesh give); false otherwise.
// Floating-point labels must be whole numbers.
template <typename T, typename Keys, typename Find>
bool copy_labels(const Keys& keys, const std::string& name, Find find, std::vector<int>& labels)
{
  auto found = find(T());
  if(!found.second)
    return false;
  labels.clear();
  for(auto key : keys)
  {
    const double v = static_cast<double>(found.first[key]);
    if(!std::isfinite(v) || v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0)
      throw std::runtime_error("property '" + name + "' holds " + std::to_string(v) +
                               ", which is not an integer label");
    labels.push_back(static_cast<int>(v));
  }
  return true;
}

// The labels of `keys` from the property `name` of any integer or floating-point type.
template <typename Keys, typename Find>
bool read_labels(const Keys& keys, const std::string& name, Find find, std::vector<int>& labels)
{
  return copy_labels<std::int32_t>(keys, name, find, labels) || copy_labels<std::uint32_t>(keys, name, find, labels) ||
         copy_labels<std::int16_t>(keys, name, find, labels) || copy_labels<std::uint16_t>(keys, name, find, labels) ||
         copy_labels<std::int8_t>(keys, name, find, labels) || copy_labels<std::uint8_t>(keys, name, find, labels) ||
         copy_labels<float>(keys, name, find, labels) || copy_labels<double>(keys, name, find, labels);
}

bool read_point_labels(const Point_set& points, const std::string& name, std::vector<int>& labels)
{
  return read_labels(points, name, [&](auto type) { return points.template property_map<decltype(type)>(name); },
                     labels);
}

bool read_face_labels(const Mesh& mesh, const std::string& name, std::vector<int>& labels)
{
  return read_labels(
    mesh.faces(), name,
    [&](auto type) { return mesh.template property_map<Mesh::Face_index, decltype(type)>("f:" + name); }, labels);
}


// A label per face from its colour (OFF), a label per distinct colour in the order the faces
// meet them; false when the mesh has no face colours.
bool face_labels_from_colours(const Mesh& mesh, std::vector<int>& labels)
{
  auto colours = mesh.property_map<Mesh::Face_index, CGAL::IO::Color>("f:color");
  if(!colours.second)
    return false;
  std::map<std::array<unsigned char, 3>, int> ids;
  labels.clear();
  for(Mesh::Face_index f : mesh.faces())
  {
    const CGAL::IO::Color c = colours.first[f];
    const auto it = ids.emplace(std::array<unsigned char, 3>{c.red(), c.green(), c.blue()}, int(ids.size())).first;
    labels.push_back(it->second);
  }
  return true;
}

// A mesh file drawn with its face labels: the faces are fanned into triangles, which keep
// their face's label.
int render_mesh_file(const std::string& input, const std::string& output, const std::string& label_property,
                     bool label_property_given, const std::string* title, bool legend,
                     lcch_render::Render_options& options)
{
  Mesh mesh;
  std::vector<int> face_labels;
  try
  {
    // Surface_mesh's own readers keep the PLY face properties and the OFF face colours.
    const bool ply = CGAL::LCCH_segmentation::internal::lower_extension(input) == "ply";
    std::ifstream in(input, std::ios::binary);
    if(!(ply ? CGAL::IO::read_PLY(in, mesh) : CGAL::IO::read_OFF(in, mesh)) || mesh.is_empty())
      throw std::runtime_error("cannot read '" + input + "' as a polygon mesh (bad data, or faces that are not a "
                               "manifold surface)");
    const bool labelled =
      ply ? read_face_labels(mesh, label_property, face_labels) : face_labels_from_colours(mesh, face_labels);
    if(!labelled && label_property_given)
      throw std::runtime_error("'" + input + "' has no numeric face property '" + label_property + "'");
    if(!labelled)
      std::cerr << "lcch_render: note: '" << input << "' has no face labels, the faces are drawn grey\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "lcch_render: " << e.what() << "\n";
    return 1;
  }
  std::vector<std::array<double, 3> > vertices(mesh.number_of_vertices());
  for(Mesh::Vertex_index v : mesh.vertices())
    vertices[v] = {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()};
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<int> triangle_labels;
  std::size_t f = 0;
  for(Mesh::Face_index face : mesh.faces())
  {
    std::vector<std::size_t> corners;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
      corners.push_back(v);
    for(std::size_t k = 1; k + 1 < corners.size(); ++k)
    {
      triangles.push_back({corners[0], corners[k], corners[k + 1]});
      if(!face_labels.empty())
        triangle_labels.push_back(face_labels[f]);
    }
    ++f;
  }
  std::set<int> distinct;
  for(int l : face_labels)
    if(l >= 0)
      distinct.insert(l);
  const std::string counts =
    std::to_string(mesh.number_of_faces()) + " faces, " +
    (face_labels.empty() ? std::string("no labels") : std::to_string(distinct.size()) + " labels");
  if(title)
    options.title = title->empty() ? base_name(input) + "  " + counts : *title;
  options.legend = title && legend && !face_labels.empty();
  std::string error;
  if(!lcch_render::render_mesh(vertices, triangles, triangle_labels, options, output, &error))
  {
    std::cerr << "lcch_render: " << error << "\n";
    return 1;
  }
  std::cout << "lcch_render: " << counts << ", " << options.views.size() << " views -> " << output << " ("
            << lcch_render::image_width(options) << " x " << lcch_render::image_height(options) << ")\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::string input, output, label_property = "label", title;
  bool label_property_given = false, title_given = false, no_title = false, no_legend = false;
  lcch_render::Render_options options;
  long n_views = 3, size = 400;
  try
  {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc)
          throw Usage_error(a + " expects a value");
        return argv[++i];
      };
      if(a == "-h" || a == "--help")
      {
        usage(std::cout);
        return 0;
      }
      else if(a == "-o")
        output = value();
      else if(a == "--label-property")
      {
        label_property = value();
        label_property_given = true;
        if(label_property.empty())
          throw Usage_error("--label-property expects a property name");
      }
      else if(a == "--views")
        n_views = parse_integer(a, value(), 1, 6);
      else if(a == "--size")
        size = parse_integer(a, value(), 16, 2048);
      else if(a == "--title")
      {
        title = value();
        title_given = true;
      }
      else if(a == "--no-title")
        no_title = true;
      else if(a == "--no-legend")
        no_legend = true;
      else if(a == "--no-outline")
        options.outline = false;
      else if(a == "--up")
      {
        const std::string axis = value();
        if(axis == "x")
          options.up_axis = 0;
        else if(axis == "y")
          options.up_axis = 1;
        else if(axis == "z")
          options.up_axis = 2;
        else
          throw Usage_error("--up expects x, y or z, got '" + axis + "'");
      }
      else if(!a.empty() && a[0] == '-')
        throw Usage_error("unknown option '" + a + "'");
      else if(input.empty())
        input = a;
      else
        throw Usage_error("more than one input file ('" + input + "', '" + a + "')");
    }
    if(input.empty())
      throw Usage_error("no input file");
    if(output.empty())
      throw Usage_error("no output file (-o OUT.png)");
  }
  catch(const Usage_error& e)
  {
    std::cerr << "lcch_render: " << e.what() << " (lcch_render --help for the usage)\n";
    return 2;
  }

  options.width = options.height = static_cast<int>(size);
  options.views = lcch_render::standard_views(static_cast<std::size_t>(n_views));
  // The title scale follows the view size, so that the band stays readable and not too large.
  options.title_scale = size >= 300 ? 2 : 1;
  try
  {
    if(std::ifstream(input) && CGAL::LCCH_segmentation::internal::declares_faces(input))
    {
      const std::string no_title_given;
      return render_mesh_file(input, output, label_property, label_property_given,
                              no_title ? nullptr : title_given ? &title : &no_title_given, !no_legend, options);
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "lcch_render: " << e.what() << "\n";
    return 1;
  }

  Point_set points;
  std::vector<int> labels;
  try
  {
    if(!has_ply_extension(input))
      throw std::runtime_error("'" + input + "' is not a .ply file (or an .off mesh)");
    {
      std::ifstream probe(input, std::ios::binary);
      if(!probe)
        throw std::runtime_error("cannot open '" + input + "'");
      if(probe.peek() == std::ifstream::traits_type::eof())
        throw std::runtime_error("'" + input + "' is empty");
    }
    bool ok = false;
    try
    {
      std::ifstream in(input, std::ios::binary);
      ok = CGAL::IO::read_PLY(in, points);
    }
    catch(const std::exception& e)
    {
      throw std::runtime_error("cannot parse '" + input + "': " + e.what());
    }
    if(!ok)
      throw std::runtime_error("cannot parse '" + input + "' as a PLY point set (bad header, truncated data or "
                               "wrong property types)");
    if(points.empty())
      throw std::runtime_error("'" + input + "' holds no point");
    if(!read_point_labels(points, label_property, labels))
    {
      if(label_property_given)
      {
        std::string names;
        for(const std::string& p : points.properties())
          if(p != "index" && p != "point" && p != "normal")
            names += (names.empty() ? "" : ", ") + p;
        throw std::runtime_error("'" + input + "' has no numeric property '" + label_property + "' (it has: " +
                                 (names.empty() ? std::string("none") : names) + ")");
      }
      std::cerr << "lcch_render: note: '" << input << "' has no property '" << label_property
                << "', the points are drawn grey\n";
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "lcch_render: " << e.what() << "\n";
    return 1;
  }

  std::vector<std::array<double, 3> > xyz, normals;
  xyz.reserve(points.size());
  std::size_t non_finite = 0;
  for(Point_set::Index i : points)
  {
    const Point& p = points.point(i);
    xyz.push_back({p.x(), p.y(), p.z()});
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      ++non_finite;
  }
  if(non_finite == xyz.size())
  {
    std::cerr << "lcch_render: '" << input << "' has no point with finite coordinates\n";
    return 1;
  }
  if(non_finite > 0)
    std::cerr << "lcch_render: note: " << non_finite << " points with a non-finite coordinate are skipped\n";
  bool use_normals = false;
  if(points.has_normal_map())
  {
    normals.reserve(points.size());
    for(Point_set::Index i : points)
    {
      const Vector& n = points.normal(i);
      normals.push_back({n.x(), n.y(), n.z()});
      if(n.squared_length() > 0)
        use_normals = true;  // a normal map of zeros only is no normal map
    }
  }

  std::set<int> distinct;  // the labels drawn in colour; the negative ones are all grey
  bool unlabelled = false;
  for(int l : labels)
  {
    if(l >= 0)
      distinct.insert(l);
    else
      unlabelled = true;
  }
  const std::string label_count = std::to_string(distinct.size()) + " labels" + (unlabelled ? " + unlabelled" : "");
  if(!no_title)
  {
    if(title_given)
      options.title = title;
    else
    {
      options.title = base_name(input) + "  " + std::to_string(xyz.size() - non_finite) + " points";
      if(!labels.empty())
        options.title += ", " + label_count + " (" + label_property + ")";
      if(!use_normals)
        options.title += ", no normals";
    }
    options.legend = !no_legend && !labels.empty();
  }

  std::string error;
  if(!lcch_render::render_points(xyz, use_normals ? &normals : nullptr, labels, options, output, &error))
  {
    std::cerr << "lcch_render: " << error << "\n";
    return 1;
  }
  std::cout << "lcch_render: " << xyz.size() - non_finite << " points, "
            << (labels.empty() ? std::string("no labels") : label_count) << ", "
            << options.views.size() << " views -> " << output << " (" << lcch_render::image_width(options) << " x "
            << lcch_render::image_height(options) << ")\n";
  return 0;
}
