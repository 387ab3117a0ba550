/*!
\ingroup PkgLCCHSegmentationConcepts
\cgalConcept

A label map receives the segment of every input point: `CGAL::LCCH_segmentation::segment_point_set()`
writes the label `0..K-1` of the element `p` of its point range with `put(map, p, label)`, once
for every element, after the whole computation and only if it succeeded.

The key type is the value type of the iterator of the point range: the map is a map over the
same elements as the range's `point_map` and `normal_map`. The value type is an arithmetic type
(an integer type in practice) to which the labels are converted with `static_cast`; it must hold
`K - 1`.

A map that knows how many values it holds, as the property maps of a `CGAL::Point_set_3` do
through `begin()` and `end()`, and whose keys convert to `std::size_t`, is checked before any
work: a key beyond its end raises `CGAL::LCCH_segmentation::Invalid_input_error`, and so does a
value type whose largest value is below `K - 1`, checked once `K` is known, before anything is
written. Other maps (over a `std::vector` or a raw array) cannot tell their size: that they
accept every element of the range as a key is a precondition.

The map is taken by value: a copy must write to the same values, as property maps do.

\cgalRefines{<a href="https://www.boost.org/libs/property_map/doc/WritablePropertyMap.html">`WritablePropertyMap`</a>}

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Point_set_3<Point\, Vector>::Property_map<T>`}
\cgalHasModels{`CGAL::Pointer_property_map<T>::type`}
\cgalHasModels{`boost::associative_property_map<std::map<Key\, T> >`}
\cgalHasModelsEnd

with an integer type `T`: the first over the point set it belongs to
(`point_set.add_property_map<int>("label").first`), the second, `CGAL::make_property_map()` of a
`std::vector<T>`, over a range of indices `0..n-1` or a `CGAL::Point_set_3` (whose indices
convert to `std::size_t`), the third over a range whose value type is `Key`.
*/
class LabelMap
{
public:
  /// \name Types
  /// They are read through `boost::property_traits<LabelMap>`.
  /// @{

  /// The value type of the iterator of the point range.
  typedef unspecified_type key_type;
  /// An arithmetic type that holds every label `0..K-1`.
  typedef unspecified_type value_type;
  /// A tag convertible to `boost::writable_property_map_tag`.
  typedef unspecified_type category;
  /// @}

  /// \name Free Function
  /// @{

  /// Writes `label` as the segment of the element `key` of the range.
  friend void put(const LabelMap& map, const key_type& key, const value_type& label);
  /// @}
};
