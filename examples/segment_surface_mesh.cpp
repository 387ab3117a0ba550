// segment_surface_mesh: the counterpart of CGAL's segmentation_from_sdf_values_SM_example.cpp.
// Reads a triangle mesh into a CGAL::Surface_mesh, gives every face a segment with
// segment_mesh(), prints the number of segments and writes the mesh with a colour per segment.
//
//   segment_surface_mesh [INPUT.off [OUTPUT.off]]   (default: data/dumbbell.off, dumbbell_segments.off)

#include <CGAL/LCCH_segmentation/segment_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Face_index Face;

namespace LS = CGAL::LCCH_segmentation;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "data/dumbbell.off";
  const std::string output = argc > 2 ? argv[2] : "dumbbell_segments.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "segment_surface_mesh: '" << input << "' is not a triangle mesh\n";
    return EXIT_FAILURE;
  }

  // Where CGAL's example asks for the number of clusters and the smoothing lambda, segment_mesh()
  // asks for nothing: its defaults are the benchmark's. Named parameters would set
  // `granularity`, `number_of_samples` and the rest.
  Mesh::Property_map<Face, std::size_t> segment = mesh.add_property_map<Face, std::size_t>("f:segment").first;
  std::size_t number_of_segments = 0;
  try
  {
    number_of_segments = LS::segment_mesh(mesh, segment);
  }
  catch(const LS::Invalid_input_error& e) // a mesh without area, non-finite coordinates, ...
  {
    std::cerr << "segment_surface_mesh: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "Number of segments: " << number_of_segments << "\n";

  // A colour per segment, spread around the hue circle, written as OFF face colours.
  Mesh::Property_map<Face, CGAL::IO::Color> colour = mesh.add_property_map<Face, CGAL::IO::Color>("f:color").first;
  for(Face f : faces(mesh))
  {
    const double hue = 360. * double(segment[f]) / double(number_of_segments);
    colour[f] = CGAL::IO::Color(0, 0, 0).set_hsv(hue, 75., 90.);
  }
  std::ofstream out(output);
  if(!CGAL::IO::write_OFF(out, mesh))
  {
    std::cerr << "segment_surface_mesh: cannot write '" << output << "'\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << "\n";
  return EXIT_SUCCESS;
}
