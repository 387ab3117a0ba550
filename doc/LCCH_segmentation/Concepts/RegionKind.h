/*!
\ingroup PkgLCCHSegmentationConcepts
\cgalConcept

A region kind tells the region-growing engine `CGAL::LCCH_segmentation::grow_regions()` where
regions start, which neighbors may join them, how small a region may be, and what kind of region
it makes. The engine knows nothing of geometry; a kind knows nothing of growing. Points and
graph entries are the indices of a `CGAL::LCCH_segmentation::Neighborhood_graph`, and a kind
usually reads per-point and per-entry values computed over that graph, such as the
`CGAL::LCCH_segmentation::Concave_convex_features` of stage 1.

A model is passed by const reference and is not copied; its member functions are called many
times and should be cheap and free of side effects: the engine's result is deterministic only if
they are.

\cgalHasModelsBegin
\cgalHasModels{CGAL::LCCH_segmentation::Boundary_region_kind}
\cgalHasModels{CGAL::LCCH_segmentation::Planar_region_kind}
\cgalHasModels{CGAL::LCCH_segmentation::Convex_region_kind}
\cgalHasModels{CGAL::LCCH_segmentation::Weak_concave_region_kind}
\cgalHasModelsEnd
*/
class RegionKind
{
public:
  /// Whether the unassigned point `i` may start a region.
  bool is_seed(std::size_t i) const;

  /// The priority of seed `i`: seeds are tried by decreasing priority, ties by increasing index.
  double seed_priority(std::size_t i) const;

  /// Whether the unassigned point `j`, the neighbor of the region point `i` through the graph
  /// entry `entry` (`graph.target(entry) == j`), joins the region grown from `seed`.
  bool may_join(std::size_t seed, std::size_t i, std::size_t j, std::size_t entry) const;

  /// Regions with fewer points are dissolved: their points become unassigned again, and for the
  /// rest of the same call they neither seed a region nor join one.
  std::size_t minimum_region_size() const;

  /// The kind given to the regions grown.
  CGAL::LCCH_segmentation::Region_kind kind() const;
};
