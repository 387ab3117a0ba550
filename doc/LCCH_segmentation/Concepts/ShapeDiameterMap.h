/*!
\ingroup PkgLCCHSegmentationConcepts
\cgalConcept

A shape diameter map receives the shape diameter of every input point:
`CGAL::LCCH_segmentation::compute_shape_diameter_function()` writes the value of the element `p`
of its point range with `put(map, p, value)`, a `double`, once for every element, after the
computation, `CGAL::LCCH_segmentation::no_sdf_value` for the points that get none (and for all
of them when the callback stops the computation).

The key type is the value type of the iterator of the point range: the map is a map over the
same elements as the range's `point_map` and `normal_map`. The value type is `double`, or a type
`double` converts to (`float`).

The map's size is not checked: that it accepts every element of the range as a key is a
precondition. The map is taken by value: a copy must write to the same values, as property maps
do.

\cgalRefines{<a href="https://www.boost.org/libs/property_map/doc/WritablePropertyMap.html">`WritablePropertyMap`</a>}

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Point_set_3<Point\, Vector>::Property_map<double>`}
\cgalHasModels{`CGAL::Pointer_property_map<double>::type`}
\cgalHasModels{`boost::associative_property_map<std::map<Key\, double> >`}
\cgalHasModelsEnd

the first over the point set it belongs to (`point_set.add_property_map<double>("sdf").first`),
the second, `CGAL::make_property_map()` of a `std::vector<double>`, over a range of indices
`0..n-1` or a `CGAL::Point_set_3` (whose indices convert to `std::size_t`), the third over a
range whose value type is `Key`.
*/
class ShapeDiameterMap
{
public:
  /// \name Types
  /// They are read through `boost::property_traits<ShapeDiameterMap>`.
  /// @{

  /// The value type of the iterator of the point range.
  typedef unspecified_type key_type;
  /// `double`, or a type that `double` converts to.
  typedef unspecified_type value_type;
  /// A tag convertible to `boost::writable_property_map_tag`.
  typedef unspecified_type category;
  /// @}

  /// \name Free Function
  /// @{

  /// Writes `value`, the shape diameter of the element `key` of the range or `no_sdf_value`.
  friend void put(const ShapeDiameterMap& map, const key_type& key, double value);
  /// @}
};
