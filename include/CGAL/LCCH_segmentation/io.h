// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading point sets with CGAL::IO, with errors that name the problem.

#ifndef CGAL_LCCH_SEGMENTATION_IO_H
#define CGAL_LCCH_SEGMENTATION_IO_H

#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::string lower_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  if(dot == std::string::npos || filename.find_first_of("/\\", dot) != std::string::npos)
    return std::string();
  std::string ext = filename.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The whole file, or throws.
inline std::string file_contents(const std::string& filename)
{
  std::ifstream in(filename, std::ios::binary);
  if(!in)
    throw Invalid_input_error("cannot open '" + filename + "'");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// A non-negative decimal integer made of digits only, at most 1e15 (no file of ours holds more).
inline bool parse_count(const std::string& text, unsigned long long& value)
{
  if(text.empty() || text.size() > 15)
    return false;
  value = 0;
  for(char c : text)
  {
    if(c < '0' || c > '9')
      return false;
    value = value * 10 + static_cast<unsigned long long>(c - '0');
  }
  return true;
}

// Size in bytes of a PLY scalar type (the names CGAL's reader knows), 0 for an unknown name.
inline std::size_t ply_type_size(const std::string& type, bool& floating)
{
  floating = type == "float" || type == "float32" || type == "double" || type == "float64";
  if(type == "char" || type == "int8" || type == "uchar" || type == "uint8")
    return 1;
  if(type == "short" || type == "int16" || type == "ushort" || type == "uint16")
    return 2;
  if(type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if(type == "double" || type == "float64")
    return 8;
  return 0;
}

// A property of a PLY element as its header declares it.
struct Ply_property
{
  std::string name;
  bool list = false;
  std::size_t size = 0;       // bytes of a value (of an item for a list)
  std::size_t count_size = 0; // bytes of the count of a list
  bool count_signed = false;
  std::string type;           // type of a value (of an item for a list)
  bool floating = false;
};

struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
};

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

struct Ply_header
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t body_begin = 0; // after the 'end_header' line and its '\n'; data.size() at most
};

// Throws the error of a PLY file that the checks below reject.
struct Ply_failure
{
  const std::string& filename;

  [[noreturn]] void operator()(const std::string& what) const
  {
    throw Invalid_input_error("cannot parse '" + filename + "' as ply: " + what);
  }
};

// The words of the line that starts at `pos`, which moves past the line's '\n'.
inline std::vector<std::string> next_ply_header_line(const std::string& data, std::size_t& pos)
{
  std::size_t eol = data.find('\n', pos);
  if(eol == std::string::npos)
    eol = data.size();
  std::istringstream line(data.substr(pos, eol - pos));
  pos = eol + 1;
  std::vector<std::string> words;
  for(std::string w; line >> w;)
    words.push_back(w);
  return words;
}

inline Ply_format parse_ply_format_line(const std::vector<std::string>& words, const Ply_failure& fail)
{
  if(words.size() != 3 || words[0] != "format")
    fail("the second line is not 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
  if(words[1] == "ascii")
    return Ply_format::ascii;
  if(words[1] == "binary_little_endian")
    return Ply_format::binary_little_endian;
  if(words[1] == "binary_big_endian")
    return Ply_format::binary_big_endian;
  fail("unknown format '" + words[1] + "'");
}

// `element <name> <count>`.
inline Ply_element parse_ply_element_line(const std::vector<std::string>& words, const std::string& where,
                                          const Ply_failure& fail)
{
  Ply_element e;
  if(words.size() != 3 || !parse_count(words[2], e.count))
    fail("malformed element line" + where);
  e.name = words[1];
  return e;
}

// `property <type> <name>` or `property list <count type> <item type> <name>`. Every type must be
// one that CGAL's reader knows, the count of a list an integer: the walk through the body needs
// the size of every value.
inline Ply_property parse_ply_property_line(const std::vector<std::string>& words, const std::string& where,
                                            const Ply_failure& fail)
{
  Ply_property p;
  bool floating = false;
  if(words.size() == 5 && words[1] == "list")
  {
    p.list = true;
    p.count_size = ply_type_size(words[2], floating);
    p.count_signed = words[2] == "char" || words[2] == "int8" || words[2] == "short" || words[2] == "int16" ||
                     words[2] == "int" || words[2] == "int32";
    if(p.count_size == 0 || floating)
      fail("the count of list '" + words[4] + "' has type '" + words[2] + "', not an integer type" + where);
    p.size = ply_type_size(words[3], p.floating);
    if(p.size == 0)
      fail("unknown type '" + words[3] + "'" + where);
    p.type = words[3];
    p.name = words[4];
  }
  else if(words.size() == 3 && words[1] != "list")
  {
    p.size = ply_type_size(words[1], p.floating);
    if(p.size == 0)
      fail("unknown type '" + words[1] + "'" + where);
    p.type = words[1];
    p.name = words[2];
  }
  else
    fail("malformed property line" + where);
  return p;
}

// A property line belongs to the last element, which must not have a property of that name yet.
inline void add_ply_property(const std::vector<std::string>& words, const std::string& where,
                             std::vector<Ply_element>& elements, const Ply_failure& fail)
{
  if(elements.empty())
    fail("a property before any element" + where);
  const Ply_property p = parse_ply_property_line(words, where, fail);
  for(const Ply_property& q : elements.back().properties)
    if(q.name == p.name)
      fail("property '" + p.name + "' declared twice" + where);
  elements.back().properties.push_back(p);
}

// A header line after the format line; returns true for 'end_header'.
inline bool parse_ply_declaration_line(const std::vector<std::string>& words, std::size_t line_number,
                                       std::vector<Ply_element>& elements, const Ply_failure& fail)
{
  const std::string where = " (header line " + std::to_string(line_number) + ")";
  if(words.empty())
    fail("empty line in the header" + where);
  const std::string& keyword = words[0];
  if(keyword == "comment" || keyword == "obj_info")
    return false;
  if(keyword == "end_header")
    return true;
  if(keyword == "element")
    elements.push_back(parse_ply_element_line(words, where, fail));
  else if(keyword == "property")
    add_ply_property(words, where, elements, fail);
  else
    fail("unknown header keyword '" + keyword + "'" + where);
  return false;
}

// The header: 'ply', the format line, then elements with their properties up to 'end_header'.
inline Ply_header read_ply_header(const std::string& data, const Ply_failure& fail)
{
  Ply_header header;
  std::size_t pos = 0, line_number = 0;
  bool ended = false;
  while(pos < data.size() && !ended)
  {
    const std::vector<std::string> words = next_ply_header_line(data, pos);
    ++line_number;
    if(line_number == 1)
    {
      if(words.size() != 1 || words[0] != "ply")
        fail("the first line is not 'ply'");
    }
    else if(line_number == 2)
      header.format = parse_ply_format_line(words, fail);
    else
      ended = parse_ply_declaration_line(words, line_number, header.elements, fail);
  }
  if(!ended)
    fail("the header has no 'end_header' line");
  // A last header line without '\n' leaves `pos` one past the end.
  header.body_begin = (std::min)(pos, data.size());
  return header;
}

inline const Ply_property* find_ply_property(const Ply_element& element, const char* name)
{
  for(const Ply_property& p : element.properties)
    if(p.name == name)
      return &p;
  return nullptr;
}

// The one 'vertex' element.
inline const Ply_element& find_ply_vertex_element(const std::vector<Ply_element>& elements, const Ply_failure& fail)
{
  const Ply_element* vertex = nullptr;
  for(const Ply_element& e : elements)
    if(e.name == "vertex")
    {
      if(vertex != nullptr)
        fail("two 'vertex' elements");
      vertex = &e;
    }
  if(vertex == nullptr)
    fail("no 'vertex' element");
  return *vertex;
}

// Positions x, y, z, and normals nx, ny, nz all three or none, each a scalar float or double.
inline void check_ply_vertex_properties(const Ply_element& vertex, const Ply_failure& fail)
{
  for(const char* name : {"x", "y", "z"})
    if(find_ply_property(vertex, name) == nullptr)
      fail(std::string("the vertices have no property '") + name + "'");
  const bool some_normal = find_ply_property(vertex, "nx") || find_ply_property(vertex, "ny") ||
                           find_ply_property(vertex, "nz");
  for(const char* name : {"x", "y", "z", "nx", "ny", "nz"})
  {
    const Ply_property* p = find_ply_property(vertex, name);
    if(p == nullptr)
    {
      if(some_normal)
        fail(std::string("the vertices have normal coordinates but no '") + name + "'");
      continue;
    }
    if(p->list || !p->floating)
      fail(std::string("vertex property '") + name + "' is " + (p->list ? "a list" : "of type '" + p->type + "'") +
           "; positions and normals must be float or double");
  }
}

// An element that has rows must say what a row holds.
inline void check_ply_element_has_properties(const Ply_element& e, const Ply_failure& fail)
{
  if(e.count > 0 && e.properties.empty())
    fail("element '" + e.name + "' has no property");
}

inline void fail_ply_data_after_the_elements(const Ply_element& vertex, const Ply_failure& fail)
{
  fail("data after the last of the " + std::to_string(vertex.count) +
       " vertices and other elements its header declares");
}

// Moves `pos` past the blanks and the word that follow it; false when no word is left.
inline bool next_ply_ascii_word(const std::string& data, std::size_t& pos, std::size_t& begin, std::size_t& length)
{
  const std::size_t end = data.size();
  while(pos < end && is_space(data[pos]))
    ++pos;
  begin = pos;
  while(pos < end && !is_space(data[pos]))
    ++pos;
  length = pos - begin;
  return length > 0;
}

// The items of a list in row `r` of `e`, after its length, the word at `begin`.
inline void check_ply_ascii_list(const std::string& data, std::size_t& pos, std::size_t begin, std::size_t length,
                                 const Ply_element& e, unsigned long long r, const Ply_property& p,
                                 const Ply_failure& fail)
{
  unsigned long long items = 0;
  if(!parse_count(data.substr(begin, length), items))
    fail("list '" + p.name + "' of " + e.name + " " + std::to_string(r) + " has a bad length '" +
         data.substr(begin, (std::min)(length, std::size_t(20))) + "'");
  // Every item takes at least two bytes (a digit and a separator).
  if(items > (data.size() - pos) / 2 + 1)
    fail("list '" + p.name + "' of " + e.name + " " + std::to_string(r) + " declares " + std::to_string(items) +
         " items, more than the file holds (truncated file)");
  for(unsigned long long k = 0; k < items; ++k)
    if(!next_ply_ascii_word(data, pos, begin, length))
      fail("the file ends in list '" + p.name + "' of " + e.name + " " + std::to_string(r) + " (truncated file)");
}

// One word per scalar property and a length followed by that many words per list, in every row.
inline void check_ply_ascii_element(const std::string& data, std::size_t& pos, const Ply_element& e,
                                    const Ply_failure& fail)
{
  check_ply_element_has_properties(e, fail);
  for(unsigned long long r = 0; r < e.count; ++r)
    for(const Ply_property& p : e.properties)
    {
      std::size_t begin = 0, length = 0;
      if(!next_ply_ascii_word(data, pos, begin, length))
        fail("the file ends in " + e.name + " " + std::to_string(r) + " of the " + std::to_string(e.count) +
             " its header declares (truncated file)");
      if(p.list)
        check_ply_ascii_list(data, pos, begin, length, e, r, p, fail);
    }
}

// The words of every element, then blanks only.
inline void check_ply_ascii_body(const std::string& data, const Ply_header& header, const Ply_element& vertex,
                                 const Ply_failure& fail)
{
  std::size_t pos = header.body_begin;
  for(const Ply_element& e : header.elements)
    check_ply_ascii_element(data, pos, e, fail);
  while(pos < data.size() && is_space(data[pos]))
    ++pos;
  if(pos < data.size())
    fail_ply_data_after_the_elements(vertex, fail);
}

// The length of a binary list at `pos`, which moves past it; -1 for a negative length.
inline long long read_ply_binary_list_length(const std::string& data, std::size_t& pos, const Ply_property& p,
                                             Ply_format format)
{
  unsigned long long v = 0;
  for(std::size_t b = 0; b < p.count_size; ++b)
  {
    const std::size_t byte_index = format == Ply_format::binary_little_endian ? p.count_size - 1 - b : b;
    const unsigned char byte = static_cast<unsigned char>(data[pos + byte_index]);
    v = (v << 8) | byte;
  }
  pos += p.count_size;
  if(p.count_signed && (v >> (8 * p.count_size - 1)) != 0)
    return -1;
  return static_cast<long long>(v);
}

// Every row of `e` fits in the bytes left. The count is first checked against the bytes of a row
// without its list items, so that a huge count fails before any row is walked.
inline void check_ply_binary_element(const std::string& data, std::size_t& pos, const Ply_element& e,
                                     Ply_format format, const Ply_failure& fail)
{
  const std::size_t end = data.size();
  check_ply_element_has_properties(e, fail);
  if(e.count == 0) // no rows, and maybe no property to size a row with
    return;
  bool fixed = true;
  std::size_t row = 0;
  for(const Ply_property& p : e.properties)
  {
    fixed = fixed && !p.list;
    row += p.list ? p.count_size : p.size;
  }
  const auto truncated = [&]() {
    fail("the file is shorter than the " + std::to_string(e.count) + " " + e.name +
         " rows its header declares (truncated file)");
  };
  if(e.count > (end - pos) / row)
    truncated();
  if(fixed)
  {
    pos += std::size_t(e.count) * row;
    return;
  }
  for(unsigned long long r = 0; r < e.count; ++r)
    for(const Ply_property& p : e.properties)
    {
      const std::size_t needed = p.list ? p.count_size : p.size;
      if(end - pos < needed)
        truncated();
      if(!p.list)
      {
        pos += p.size;
        continue;
      }
      const long long items = read_ply_binary_list_length(data, pos, p, format);
      if(items < 0)
        fail("list '" + p.name + "' of " + e.name + " " + std::to_string(r) + " has a negative length");
      if(static_cast<unsigned long long>(items) > (end - pos) / p.size)
        truncated();
      pos += std::size_t(items) * p.size;
    }
}

// The rows of every element, then at most a line break.
inline void check_ply_binary_body(const std::string& data, const Ply_header& header, const Ply_element& vertex,
                                  const Ply_failure& fail)
{
  std::size_t pos = header.body_begin;
  for(const Ply_element& e : header.elements)
    check_ply_binary_element(data, pos, e, header.format, fail);
  const std::size_t end = data.size();
  if(end - pos > 2 || (end - pos >= 1 && data[pos] != '\n' && data[pos] != '\r'))
    fail_ply_data_after_the_elements(vertex, fail);
}

// Checks a PLY file before CGAL's reader sees it, so that what it cannot handle is an error that
// names the problem and never a crash or a huge allocation: CGAL 5.5 dereferences a null pointer
// (assertions are off in release builds) when a position or normal is not a float or double,
// writes 0 for a missing coordinate, reserves whatever count the header declares, resizes a
// list to whatever count the body declares, and ignores rows the header does not declare.
// The walk through the body checks every element count and list length against the bytes left.
inline void check_ply(const std::string& filename)
{
  const std::string data = file_contents(filename);
  const Ply_failure fail{filename};
  const Ply_header header = read_ply_header(data, fail);
  const Ply_element& vertex = find_ply_vertex_element(header.elements, fail);
  check_ply_vertex_properties(vertex, fail);
  if(header.format == Ply_format::ascii)
    check_ply_ascii_body(data, header, vertex, fail);
  else
    check_ply_binary_body(data, header, vertex, fail);
}

// The vertex and face counts an OFF header declares; false when the header is not a plain
// OFF/COFF/NOFF/CNOFF one (other variants are left to CGAL's reader). CGAL's reader stops
// silently at the end of the file, so a truncated OFF file would lose its last vertices without
// this count.
inline bool off_declared_counts(const std::string& filename, unsigned long long& vertices, unsigned long long& faces)
{
  const std::string data = file_contents(filename);
  std::vector<std::string> words;
  std::size_t pos = 0;
  while(pos < data.size() && words.size() < 4)
  {
    if(data[pos] == '#')
    {
      while(pos < data.size() && data[pos] != '\n')
        ++pos;
      continue;
    }
    if(is_space(data[pos]))
    {
      ++pos;
      continue;
    }
    const std::size_t begin = pos;
    while(pos < data.size() && !is_space(data[pos]) && data[pos] != '#')
      ++pos;
    words.push_back(data.substr(begin, pos - begin));
  }
  if(words.size() < 4 || !(words[0] == "OFF" || words[0] == "COFF" || words[0] == "NOFF" || words[0] == "CNOFF"))
    return false;
  unsigned long long edges = 0;
  if(!parse_count(words[1], vertices) || !parse_count(words[2], faces) || !parse_count(words[3], edges))
    throw Invalid_input_error("cannot parse '" + filename + "' as off: malformed counts '" + words[1] + " " +
                              words[2] + " " + words[3] + "'");
  // A vertex takes at least six bytes ("0 0 0\n").
  if(vertices > (data.size() - pos) / 6 + 1)
    throw Invalid_input_error("cannot parse '" + filename + "' as off: it declares " + std::to_string(vertices) +
                              " vertices, more than the file holds (truncated file)");
  // CGAL's reader resizes its faces to the declared count before reading them; a face takes at
  // least two bytes ("0\n").
  if(faces > (data.size() - pos) / 2 + 1)
    throw Invalid_input_error("cannot parse '" + filename + "' as off: it declares " + std::to_string(faces) +
                              " faces, more than the file holds (truncated file)");
  return true;
}

// The vertex count an OFF header declares, or -1 when the header is not a plain one.
inline long long off_declared_vertices(const std::string& filename)
{
  unsigned long long vertices = 0, faces = 0;
  return off_declared_counts(filename, vertices, faces) ? static_cast<long long>(vertices) : -1;
}

// Whether a PLY or OFF file declares faces (a mesh rather than a point set), from its header.
// The file must have passed read_point_set(); false for the other formats.
inline bool declares_faces(const std::string& filename)
{
  const std::string ext = lower_extension(filename);
  if(ext == "off")
  {
    unsigned long long vertices = 0, faces = 0;
    return off_declared_counts(filename, vertices, faces) && faces > 0;
  }
  if(ext != "ply")
    return false;
  const Ply_header header = read_ply_header(file_contents(filename), Ply_failure{filename});
  for(const Ply_element& e : header.elements)
    if(e.name == "face" && e.count > 0)
      return true;
  return false;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationUtilities

  Reads a point set from a PLY, XYZ, OFF or PWN file with `CGAL::IO::read_point_set()` into
  `point_set`, which is cleared first. PLY properties other than positions and normals (such
  as a `label`) are kept as properties of the point set. For an OFF mesh the vertices are read.

  A normal map that the file declares but fills with zeros everywhere is removed, so that
  callers estimate normals instead of dividing by zero.
  \tparam Point the point type of the point set, `Kernel::Point_3` for a model of `Kernel`.
  \tparam Vector the vector type of the point set, `Kernel::Vector_3` of the same kernel.
  \param filename the file; its extension (`.ply`, `.xyz`, `.off`, `.pwn`, in any case) gives the format.
  \param point_set receives the points, their normals when the file has them, and its other PLY properties.

  A PLY file is checked before it is read: its header must be well formed, its vertices must
  have scalar `float` or `double` properties `x`, `y`, `z` (and `nx`, `ny`, `nz` all three or
  none), and its body must hold exactly the elements and list items its header declares. An
  OFF file must hold the number of vertices its header declares. So a file never loses points
  silently, and a few bytes never make the reader allocate gigabytes.

  On error `point_set` is left empty.

  \throws Invalid_input_error if the file cannot be opened, its format is not one of the four,
          it cannot be parsed (malformed header, missing positions, wrong property types,
          truncated, more data than the header declares), it holds no point, or a coordinate is
          not finite; the message names the file and the problem.
*/
template <typename Point, typename Vector>
void read_point_set(const std::string& filename, CGAL::Point_set_3<Point, Vector>& point_set)
{
  point_set.clear();
  const std::string ext = internal::lower_extension(filename);
  if(ext != "ply" && ext != "xyz" && ext != "off" && ext != "pwn")
    throw Invalid_input_error("cannot read '" + filename +
                              "': unknown format (expected .ply, .xyz, .off or .pwn)");
  {
    std::ifstream probe(filename, std::ios::binary);
    if(!probe)
      throw Invalid_input_error("cannot open '" + filename + "'");
    if(probe.peek() == std::ifstream::traits_type::eof())
      throw Invalid_input_error("'" + filename + "' is empty");
  }
  long long declared_vertices = -1;
  if(ext == "ply")
    internal::check_ply(filename);
  else if(ext == "off")
    declared_vertices = internal::off_declared_vertices(filename);
  bool ok = false;
  try
  {
    ok = CGAL::IO::read_point_set(filename, point_set);
  }
  catch(const std::exception& e)
  {
    point_set.clear();
    throw Invalid_input_error("cannot parse '" + filename + "': " + e.what());
  }
  if(!ok)
  {
    point_set.clear();
    throw Invalid_input_error("cannot parse '" + filename + "' as " + ext +
                              " (truncated file, wrong property types or malformed header)");
  }
  if(point_set.empty())
    throw Invalid_input_error("'" + filename + "' holds no point");
  if(declared_vertices >= 0 && point_set.size() != std::size_t(declared_vertices))
  {
    const std::size_t read = point_set.size();
    point_set.clear();
    throw Invalid_input_error("cannot parse '" + filename + "' as off: its header declares " +
                              std::to_string(declared_vertices) + " vertices, the file holds " + std::to_string(read) +
                              " (truncated file)");
  }
  for(auto it = point_set.begin(); it != point_set.end(); ++it)
  {
    const Point& p = point_set.point(*it);
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
    {
      const std::size_t index = std::size_t(*it);
      point_set.clear(); // an error leaves the point set empty
      throw Invalid_input_error("'" + filename + "': point " + std::to_string(index) +
                                " has a non-finite coordinate");
    }
  }
  if(point_set.has_normal_map())
  {
    bool all_zero = true;
    for(auto it = point_set.begin(); it != point_set.end() && all_zero; ++it)
      all_zero = point_set.normal(*it) == CGAL::NULL_VECTOR;
    if(all_zero)
      point_set.remove_normal_map();
  }
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_IO_H
