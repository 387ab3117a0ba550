// Builds the neighborhood graph of a few points through the installed headers.
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/Simple_cartesian.h>
#include <iostream>
#include <vector>

int main()
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  std::vector<Point> points;
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 5; ++j)
      points.emplace_back(i, j, 0.);
  const auto graph = CGAL::LCCH_segmentation::build_neighborhood_graph(
    points, CGAL::LCCH_segmentation::parameters::number_of_neighbors(4));
  std::cout << graph.number_of_points() << " points, " << graph.number_of_edges() << " edges\n";
  return graph.number_of_points() == 25 && graph.number_of_edges() >= 50 ? 0 : 1;
}
