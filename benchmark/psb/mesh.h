// Princeton Segmentation Benchmark: triangle meshes and per-face segmentation files.
//
// Standard library only. Readers throw std::runtime_error naming the file and the problem.
#ifndef LCCH_PSB_MESH_H
#define LCCH_PSB_MESH_H

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace psb {

using Point3 = std::array<double, 3>;

/// A triangle mesh: vertex positions and faces as vertex-index triples.
struct Mesh {
  std::vector<Point3> vertices;
  std::vector<std::array<int, 3>> faces;
};

namespace detail {

inline std::string read_whole_file(const std::string& path, const char* who) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::string(who) + ": cannot open '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(std::string(who) + ": error while reading '" + path + "'");
  return text;
}

/// Splits a text into lines; strips '#' comments and surrounding whitespace; skips empty lines.
/// Remembers 1-based line numbers for error messages.
class LineReader {
public:
  explicit LineReader(std::string_view text) : text_(text) {}

  /// Next non-empty line (comments removed); false at end of text.
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view l = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_number_;
      std::size_t hash = l.find('#');
      if (hash != std::string_view::npos) l = l.substr(0, hash);
      l = trim(l);
      if (!l.empty()) {
        line = l;
        return true;
      }
    }
    return false;
  }
  std::size_t line_number() const { return line_number_; }

  static std::string_view trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && is_space(s[b])) ++b;
    while (e > b && is_space(s[e - 1])) --e;
    return s.substr(b, e - b);
  }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

/// Tokenizer over one line.
class Tokens {
public:
  explicit Tokens(std::string_view line) : s_(line) {}
  bool next(std::string_view& tok) {
    while (pos_ < s_.size() && LineReader::is_space(s_[pos_])) ++pos_;
    if (pos_ >= s_.size()) return false;
    std::size_t b = pos_;
    while (pos_ < s_.size() && !LineReader::is_space(s_[pos_])) ++pos_;
    tok = s_.substr(b, pos_ - b);
    return true;
  }
  std::string_view rest() const { return s_.substr(std::min(pos_, s_.size())); }

private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

template <class T>
bool parse_number(std::string_view tok, T& value) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  auto r = std::from_chars(b, e, value);
  return r.ec == std::errc() && r.ptr == e;
}

inline std::runtime_error parse_error(const char* who, const std::string& path, std::size_t line,
                                      const std::string& what) {
  std::ostringstream os;
  os << who << ": '" << path << "'";
  if (line > 0) os << ", line " << line;
  os << ": " << what;
  return std::runtime_error(os.str());
}

}  // namespace detail

/// Reads an OFF file (also the COFF/NOFF/CNOFF variants: extra per-vertex and per-face values
/// after the coordinates / indices are ignored). Polygons with more than three vertices are
/// triangulated fan-wise (v0, vi, vi+1), so a polygonal file yields more faces than it declares;
/// the Princeton meshes are all triangles. Throws std::runtime_error on malformed input.
inline Mesh read_off(const std::string& path) {
  const char* who = "psb::read_off";
  const std::string text = detail::read_whole_file(path, who);
  detail::LineReader lines(text);
  std::string_view line, tok;

  if (!lines.next(line)) throw detail::parse_error(who, path, 0, "empty file, expected an 'OFF' header");
  detail::Tokens header(line);
  header.next(tok);
  if (tok.size() < 3 || tok.substr(tok.size() - 3) != "OFF")
    throw detail::parse_error(who, path, lines.line_number(),
                              "expected an 'OFF' header, found '" + std::string(tok) + "'");
  if (tok.find("4") != std::string_view::npos || tok.find("n") == 0)
    throw detail::parse_error(who, path, lines.line_number(),
                              "unsupported OFF variant '" + std::string(tok) + "' (only 3D OFF)");

  // Counts: on the header line or on the next non-empty line.
  long long counts[3] = {-1, -1, 0};
  int ncounts = 0;
  {
    detail::Tokens t(header.rest());
    while (ncounts < 3 && t.next(tok)) {
      if (!detail::parse_number(tok, counts[ncounts]))
        throw detail::parse_error(who, path, lines.line_number(),
                                  "bad element count '" + std::string(tok) + "'");
      ++ncounts;
    }
  }
  if (ncounts == 0) {
    if (!lines.next(line)) throw detail::parse_error(who, path, 0, "missing vertex/face counts");
    detail::Tokens t(line);
    while (ncounts < 3 && t.next(tok)) {
      if (!detail::parse_number(tok, counts[ncounts]))
        throw detail::parse_error(who, path, lines.line_number(),
                                  "bad element count '" + std::string(tok) + "'");
      ++ncounts;
    }
  }
  if (ncounts < 2 || counts[0] < 0 || counts[1] < 0)
    throw detail::parse_error(who, path, lines.line_number(),
                              "expected 'nvertices nfaces [nedges]' counts");
  const std::size_t nv = static_cast<std::size_t>(counts[0]);
  const std::size_t nf = static_cast<std::size_t>(counts[1]);

  Mesh mesh;
  mesh.vertices.reserve(nv);
  mesh.faces.reserve(nf);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!lines.next(line))
      throw detail::parse_error(who, path, 0,
                                "unexpected end of file: read " + std::to_string(i) + " of " +
                                    std::to_string(nv) + " vertices");
    detail::Tokens t(line);
    Point3 p{};
    for (int c = 0; c < 3; ++c) {
      if (!t.next(tok) || !detail::parse_number(tok, p[c]) || !std::isfinite(p[c]))
        throw detail::parse_error(who, path, lines.line_number(),
                                  "vertex " + std::to_string(i) + ": expected 3 finite coordinates");
    }
    mesh.vertices.push_back(p);
  }
  std::vector<int> poly;
  for (std::size_t i = 0; i < nf; ++i) {
    if (!lines.next(line))
      throw detail::parse_error(who, path, 0,
                                "unexpected end of file: read " + std::to_string(i) + " of " +
                                    std::to_string(nf) + " faces");
    detail::Tokens t(line);
    long long n = 0;
    if (!t.next(tok) || !detail::parse_number(tok, n) || n < 3)
      throw detail::parse_error(who, path, lines.line_number(),
                                "face " + std::to_string(i) + ": expected a vertex count >= 3");
    poly.clear();
    for (long long k = 0; k < n; ++k) {
      long long idx = -1;
      if (!t.next(tok) || !detail::parse_number(tok, idx))
        throw detail::parse_error(who, path, lines.line_number(),
                                  "face " + std::to_string(i) + ": expected " + std::to_string(n) +
                                      " vertex indices");
      if (idx < 0 || static_cast<std::size_t>(idx) >= nv)
        throw detail::parse_error(who, path, lines.line_number(),
                                  "face " + std::to_string(i) + ": vertex index " + std::to_string(idx) +
                                      " out of range [0, " + std::to_string(nv) + ")");
      poly.push_back(static_cast<int>(idx));
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) mesh.faces.push_back({poly[0], poly[k], poly[k + 1]});
  }
  return mesh;
}

/// Pass as `expected_faces` to read_seg to accept any number of lines.
constexpr std::size_t any_face_count = std::numeric_limits<std::size_t>::max();

/// Reads a .seg file: one non-negative integer segment id per line, one line per face in the
/// face order of the mesh. Throws when the number of ids differs from expected_faces (unless
/// any_face_count), or on anything that is not a non-negative integer. Ids need not be
/// contiguous (the metrics relabel them), but the Princeton files use 0..K-1.
inline std::vector<int> read_seg(const std::string& path, std::size_t expected_faces) {
  const char* who = "psb::read_seg";
  const std::string text = detail::read_whole_file(path, who);
  detail::LineReader lines(text);
  std::string_view line, tok;
  std::vector<int> ids;
  if (expected_faces != any_face_count) ids.reserve(expected_faces);
  while (lines.next(line)) {
    detail::Tokens t(line);
    while (t.next(tok)) {  // tolerate several ids on one line
      long long v = 0;
      if (!detail::parse_number(tok, v))
        throw detail::parse_error(who, path, lines.line_number(),
                                  "expected an integer segment id, found '" + std::string(tok) + "'");
      if (v < 0 || v > std::numeric_limits<int>::max())
        throw detail::parse_error(who, path, lines.line_number(),
                                  "segment id " + std::to_string(v) + " out of range");
      ids.push_back(static_cast<int>(v));
    }
  }
  if (expected_faces != any_face_count && ids.size() != expected_faces)
    throw detail::parse_error(who, path, 0,
                              "holds " + std::to_string(ids.size()) + " segment ids, the mesh has " +
                                  std::to_string(expected_faces) + " faces");
  return ids;
}

/// Relabels ids to 0..K-1 keeping their order (the smallest id becomes 0). Returns K.
inline int compact_labels(std::vector<int>& labels) {
  if (labels.empty()) return 0;
  std::vector<int> distinct(labels);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.front() == 0 && distinct.back() == static_cast<int>(distinct.size()) - 1)
    return static_cast<int>(distinct.size());
  for (int& l : labels) l = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), l) - distinct.begin());
  return static_cast<int>(distinct.size());
}

/// Writes a .seg file, one id per line. Ids are made contiguous 0..K-1 first (order kept), as the
/// benchmark expects. Throws on a negative id or when the file cannot be written.
inline void write_seg(const std::string& path, const std::vector<int>& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] < 0)
      throw std::runtime_error("psb::write_seg: '" + path + "': negative segment id " +
                               std::to_string(labels[i]) + " at face " + std::to_string(i));
  std::vector<int> ids(labels);
  compact_labels(ids);
  std::string out;
  out.reserve(ids.size() * 3);
  char buf[16];
  for (int v : ids) {
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
    out.push_back('\n');
  }
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("psb::write_seg: cannot open '" + path + "' for writing");
  f.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!f) throw std::runtime_error("psb::write_seg: error while writing '" + path + "'");
}

inline double distance(const Point3& a, const Point3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// Diagonal of the axis-aligned bounding box of a point set (0 when empty).
inline double bounding_box_diagonal(const std::vector<Point3>& points) {
  if (points.empty()) return 0;
  Point3 lo = points.front(), hi = points.front();
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  return distance(lo, hi);
}

/// Area of face f.
inline double face_area(const Mesh& m, std::size_t f) {
  const Point3& a = m.vertices[m.faces[f][0]];
  const Point3& b = m.vertices[m.faces[f][1]];
  const Point3& c = m.vertices[m.faces[f][2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x = u[1] * v[2] - u[2] * v[1];
  const double y = u[2] * v[0] - u[0] * v[2];
  const double z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

/// Centroid (vertex mean) of face f.
inline Point3 face_centroid(const Mesh& m, std::size_t f) {
  const Point3& a = m.vertices[m.faces[f][0]];
  const Point3& b = m.vertices[m.faces[f][1]];
  const Point3& c = m.vertices[m.faces[f][2]];
  return {(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0};
}

inline std::vector<double> face_areas(const Mesh& m) {
  std::vector<double> a(m.faces.size());
  for (std::size_t f = 0; f < a.size(); ++f) a[f] = face_area(m, f);
  return a;
}

inline std::vector<Point3> face_centroids(const Mesh& m) {
  std::vector<Point3> c(m.faces.size());
  for (std::size_t f = 0; f < c.size(); ++f) c[f] = face_centroid(m, f);
  return c;
}

}  // namespace psb

#endif  // LCCH_PSB_MESH_H
