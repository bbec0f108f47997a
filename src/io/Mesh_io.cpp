// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Mesh_io.h"
#include "Polygon_soup_mesh.h"
#include "Mesh_builder.h"
#include "Text_input.h"
#include "Ply_check.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <vector>
#include <unistd.h>

namespace toposig {

namespace {

// The scales read: beyond them, squared lengths and areas leave the range of
// doubles (the library's own bound on coordinates, 1e150, is for distances alone).
constexpr double largest_mesh_coordinate = 1e100, smallest_mesh_extent = 1e-100;

std::string number_text(double x)
{
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string extension_of(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool file_exists(const std::string& path)
{
  std::ifstream in(path);
  return in.good();
}

/// Tells ASCII from binary STL before CGAL's reader, which guesses from a
/// "solid" at the start, then trusts the triangle count of a binary file (a
/// count too small, or 0 as some writers leave it, drops triangles without a
/// word; one too large reserves gigabytes).  Binary: the 84 bytes of the header
/// and 50 a triangle, exactly (many binary files have a header that starts with
/// "solid" too); ASCII: text that starts with "solid".
void check_stl_file(const std::string& path, std::ifstream& in)
{
  in.seekg(0, std::ios::end);
  const unsigned long long size = static_cast<unsigned long long>(in.tellg());
  in.seekg(0, std::ios::beg);
  char header[84] = {};
  in.read(header, 84);
  std::uint32_t triangles = 0;
  for (int b = 0; b < 4; ++b) triangles |= static_cast<std::uint32_t>(static_cast<unsigned char>(header[80 + b])) << (8 * b);
  const unsigned long long expected = 84 + 50ULL * triangles;
  in.clear();
  in.seekg(0, std::ios::beg);
  if (size >= 84 && size == expected) return; // binary, whatever its header says
  // Text: no control byte but white space (UTF-8 names are allowed).
  bool text = true;
  char chunk[65536];
  while (text) {
    in.read(chunk, sizeof(chunk));
    const std::streamsize n = in.gcount();
    if (n == 0) break;
    for (std::streamsize i = 0; i < n && text; ++i) {
      const unsigned char c = static_cast<unsigned char>(chunk[i]);
      text = !((c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') || c == 0x7f);
    }
  }
  in.clear();
  in.seekg(0, std::ios::beg);
  if (!text)
    throw Usage_error("cannot read " + path + " (binary STL): its header announces " +
                      counted(triangles, "triangle", "triangles") + ", " + std::to_string(expected) +
                      " bytes, and the file has " + std::to_string(size) +
                      (size < expected ? " (truncated)" : " (a wrong count in the header, or data after the triangles)"));
  std::string first;
  in >> first;
  in.clear();
  in.seekg(0, std::ios::beg);
  if (starts_with_byte_order_mark(first))
    throw Usage_error("cannot read " + path + " (ASCII STL): the file starts with a UTF-8 byte order mark, which "
                      "CGAL's reader does not skip: remove it");
  if (first != "solid")
    throw Usage_error("cannot read " + path + ": neither an ASCII STL (text that starts with \"solid\") nor a binary "
                      "STL (84 bytes of header, then 50 a triangle)");
}

/// Reads the body of a binary OFF file, from `start`, just after the "OFF BINARY"
/// line: big-endian 32-bit counts and indices, 32-bit float coordinates (then 3
/// normal, 3 colour and 2 texture floats for NOFF, COFF and STOFF, as CGAL reads them).  A face
/// ends with a colour count from 0 to 4 and that many floats in Geomview's layout
/// (and CGAL's writer); files without it (which CGAL's reader expects) are read
/// too.  Every count is checked against what the file can still hold before
/// anything is allocated, so that a corrupt face size cannot ask for gigabytes.
void read_binary_off(const std::string& path, const std::string& prefix, std::streampos start,
                     std::vector<Kernel::Point_3>& points, std::vector<std::vector<std::size_t> >& faces)
{
  const bool normals = prefix.find('N') != std::string::npos, colors = prefix.find('C') != std::string::npos;
  const bool textures = prefix.find("ST") != std::string::npos;
  const std::size_t extra_words = (normals ? 3 : 0) + (colors ? 3 : 0) + (textures ? 2 : 0); // after x, y, z
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const long long size = static_cast<long long>(in.tellg());
  // A header line that ends the file leaves no position: an empty body.
  const long long body = start == std::streampos(-1) ? 0 : size - static_cast<long long>(start);
  std::vector<unsigned char> data(static_cast<std::size_t>(std::max(0LL, body)));
  std::size_t at = 0;
  auto fail = [&](const std::string& what) {
    throw Usage_error("cannot read " + path + " (binary OFF): " + what);
  };
  if (!data.empty()) {
    in.seekg(start);
    if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()))) fail("read error");
  }
  auto word = [&](const std::string& what) { // the next big-endian 32-bit word
    if (data.size() - at < 4) fail("the file ends before " + what + " (truncated)");
    const unsigned char* b = &data[at];
    at += 4;
    return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]);
  };
  auto count = [&](const std::string& what, std::size_t words_each) { // a count the rest of the file can hold
    const std::int32_t c = static_cast<std::int32_t>(word(what));
    if (c < 0) fail(what + " is negative (" + std::to_string(c) + ")");
    if (static_cast<unsigned long long>(c) * words_each * 4 > data.size() - at)
      fail(what + " (" + std::to_string(c) + ") is more than the rest of the file can hold (truncated or corrupt)");
    return static_cast<std::size_t>(c);
  };
  const std::size_t nv = count("the vertex count", 3 + extra_words);
  const std::size_t nf = count("the face count", 1);
  word("the edge count");
  points.clear();
  points.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    double c[3];
    for (double& x : c) {
      const std::uint32_t w = word("vertex " + std::to_string(v));
      float f;
      std::memcpy(&f, &w, 4);
      x = f;
    }
    for (std::size_t k = 0; k < extra_words; ++k) word("vertex " + std::to_string(v));
    points.emplace_back(c[0], c[1], c[2]);
  }
  const std::size_t faces_start = at;
  auto read_faces = [&](bool color_count) {
    at = faces_start;
    faces.clear();
    faces.reserve(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const std::string name = "face " + std::to_string(f);
      const std::size_t k = count("the vertex count of " + name, 1);
      if (k < 3) fail(name + " has fewer than 3 vertices");
      if (k > nv) fail(name + " has " + std::to_string(k) + " vertices, more than the mesh's " + std::to_string(nv));
      std::vector<std::size_t> face(k);
      for (std::size_t j = 0; j < k; ++j) {
        const std::int32_t v = static_cast<std::int32_t>(word("the vertices of " + name));
        if (v < 0 || static_cast<std::size_t>(v) >= nv)
          fail(name + " uses vertex " + std::to_string(v) + ", but the mesh has " + counted(nv, "vertex", "vertices"));
        face[j] = static_cast<std::size_t>(v);
      }
      if (color_count) {
        const std::size_t c = count("the colour size of " + name, 1);
        if (c > 4) fail("the colour size of " + name + " must be from 0 to 4, not " + std::to_string(c));
        for (std::size_t i = 0; i < c; ++i) word("the colour of " + name);
      }
      faces.push_back(std::move(face));
    }
  };
  try {
    read_faces(true);
    // A file without colour counts can parse with them by accident: that layout
    // must then also end where the file ends.
    // (CGAL's writer ends the file with a newline.)
    std::size_t end = data.size();
    while (end > at && std::isspace(data[end - 1])) --end;
    if (at != end) fail("data after the last face");
  } catch (const Usage_error& with_count) {
    const std::size_t read_with_count = faces.size();
    try {
      read_faces(false);
    } catch (const Usage_error& without_count) {
      // Both failed: the message of the layout that went further is the one that fits the file.
      if (faces.size() > read_with_count) throw;
      throw with_count;
    }
  }
}

/// The lines of a text mesh file, as words, with `#` comments removed, and
/// messages that name the file and the line.  A control byte other than white
/// space is refused as binary data (a binary file given a text extension).
struct Text_lines
{
  std::string path;
  std::ifstream in;
  std::size_t number = 0; // of the line read last
  std::vector<std::string> tokens;

  explicit Text_lines(const std::string& p) : path(p), in(p) {}

  /// The words of the next line that has any; false at the end of the file.
  /// A line that ends with a backslash goes on on the next one (OBJ).
  bool next(bool continued_lines = false)
  {
    tokens.clear();
    std::string line;
    while (std::getline(in, line)) {
      ++number;
      if (number == 1 && starts_with_byte_order_mark(line)) line.erase(0, 3);
      for (std::size_t c = 0; c < line.size(); ++c) {
        const unsigned char byte = static_cast<unsigned char>(line[c]);
        const bool space = byte == '\t' || byte == '\r' || byte == '\v' || byte == '\f';
        if ((byte < 0x20 && !space) || byte == 0x7f)
          fail("binary data where text was expected (byte 0x" + hex_byte(byte) + " at column " + std::to_string(c + 1) +
               ")");
      }
      const std::size_t cr = line.find('\r');
      if (cr != std::string::npos && line.find_first_not_of(" \t\r", cr) != std::string::npos)
        fail("a carriage return inside the line: are the line ends CR alone (classic Mac OS)? Convert them to LF");
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      const std::size_t last = line.find_last_not_of(" \t\r");
      const bool goes_on = continued_lines && last != std::string::npos && line[last] == '\\';
      if (goes_on) line.erase(last);
      std::istringstream words(line);
      for (std::string w; words >> w;) tokens.push_back(w);
      if (!goes_on && !tokens.empty()) return true;
    }
    return !tokens.empty();
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Usage_error("cannot read " + path + ", line " + std::to_string(number) + ": " + what);
  }
};

/// A coordinate of a text file: a whole token that is a finite number.
double finite_number(const Text_lines& lines, const std::string& token, const std::string& what)
{
  char* end = nullptr;
  const double x = std::strtod(token.c_str(), &end);
  if (token.empty() || end != token.c_str() + token.size()) lines.fail(what + ": " + quoted(token) + " is not a number");
  if (!std::isfinite(x)) lines.fail(what + " has a non-finite coordinate (" + token + ")");
  return x;
}

/// Reads an ASCII OFF file (OFF, COFF, NOFF, STOFF and their combinations, with
/// `#` comments) into a polygon soup, checking every number, so that a hostile
/// file gets a message naming its line rather than reaching CGAL's scanner
/// (which converts a negative face size to an unsigned integer); a binary OFF
/// goes to read_binary_off().  Returns true.
bool read_ascii_off(const std::string& path, std::vector<Kernel::Point_3>& points,
                    std::vector<std::vector<std::size_t> >& faces, std::vector<std::size_t>& face_lines)
{
  Text_lines lines(path);
  std::ifstream& in = lines.in;
  const std::vector<std::string>& tokens = lines.tokens;
  auto next_line = [&]() { return lines.next(); };
  auto fail = [&](const std::string& what) { lines.fail(what); };
  auto whole_number = [&](const std::string& t, const char* what) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
    if (t.empty() || t[0] == '-' || t[0] == '+' || end != t.c_str() + t.size() || errno == ERANGE)
      fail(std::string(what) + " must be a whole number, not " + quoted(t));
    return static_cast<std::size_t>(v);
  };

  if (!next_line()) throw Usage_error("cannot read " + path + ": no OFF header");
  const std::string keyword = tokens[0];
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    fail("the file does not start with an OFF header (found " + quoted(keyword) + ")");
  const std::string prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.find_first_not_of("STCN") != std::string::npos)
    fail("the OFF variant " + quoted(keyword) + " is not supported (OFF, COFF, NOFF, STOFF and combinations)");
  if (tokens.size() > 1 && tokens[1] == "BINARY") {
    read_binary_off(path, prefix, in.tellg(), points, faces);
    return true;
  }
  std::vector<std::string> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (!next_line()) fail("the vertex and face counts are missing");
    counts = tokens;
  }
  if (counts.size() < 2) fail("expected the vertex and face counts");
  const std::size_t nv = whole_number(counts[0], "the vertex count");
  const std::size_t nf = whole_number(counts[1], "the face count");
  std::ifstream sizer(path, std::ios::binary | std::ios::ate);
  const unsigned long long bytes = static_cast<unsigned long long>(sizer.tellg());
  if (nv > bytes || nf > bytes || nv + nf > bytes)
    fail("the header announces " + counts[0] + " vertices and " + counts[1] + " faces, more than the " +
         std::to_string(bytes) + " bytes of the file can hold (truncated or corrupt)");

  points.clear();
  points.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    if (!next_line()) fail("the file ends after " + std::to_string(v) + " of its " + std::to_string(nv) + " vertices");
    if (tokens.size() < 3) fail("vertex " + std::to_string(v) + " has fewer than 3 coordinates");
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = finite_number(lines, tokens[k], "vertex " + std::to_string(v));
    points.emplace_back(c[0], c[1], c[2]);
  }
  faces.clear();
  faces.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!next_line()) fail("the file ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " faces");
    const std::size_t k = whole_number(tokens[0], "the number of vertices of a face");
    if (k < 3) fail("face " + std::to_string(f) + " has fewer than 3 vertices");
    if (tokens.size() < k + 1) fail("face " + std::to_string(f) + " lists fewer than its " + std::to_string(k) + " vertices");
    std::vector<std::size_t> face;
    for (std::size_t j = 1; j <= k; ++j) {
      const std::size_t v = whole_number(tokens[j], "a vertex index");
      if (v >= nv)
        fail("face " + std::to_string(f) + " uses vertex " + tokens[j] + ", but the mesh has " +
             counted(nv, "vertex", "vertices"));
      face.push_back(v);
    }
    faces.push_back(face);
    face_lines.push_back(lines.number);
  }
  if (next_line())
    fail("more data after the " + counted(nf, "face", "faces") + " the header announces (wrong counts in the header?)");
  return true;
}

/// Reads a Wavefront OBJ file into a polygon soup: `v x y z [w]` vertices (a
/// colour after them is allowed), `f` faces of 1-based indices, negative ones
/// counted back from the last vertex read, each perhaps followed by `/texture`
/// and `/normal` indices (ignored); texture coordinates, normals, groups,
/// materials, lines, points and free-form statements are skipped. Written for
/// its messages: CGAL's reader takes index 0 as a relative index, stops a face
/// at an index beyond an int (then "fewer than 3 vertices") or at a tab, and
/// reads "1.5" as 1.  Returns true (as read_ascii_off()).
bool read_obj(const std::string& path, std::vector<Kernel::Point_3>& points,
              std::vector<std::vector<std::size_t> >& faces, std::vector<std::size_t>& face_lines)
{
  static const std::set<std::string> skipped = {
      "vt", "vn", "vp", "l", "p", "o", "g", "s", "mg", "usemtl", "mtllib", "usemap", "maplib", "bevel", "lod",
      "ctech", "stech", "c_interp", "d_interp", "shadow_obj", "trace_obj", "cstype", "deg", "bmat", "step",
      "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "bsp", "bzp", "cdc", "cdp", "res",
      "csh"}; // csh runs a command: never here
  Text_lines lines(path);
  points.clear();
  faces.clear();
  std::size_t largest = 0, largest_line = 0; // the largest positive index, checked at the end
  while (lines.next(true)) {
    const std::vector<std::string>& t = lines.tokens;
    if (t[0] == "v") {
      const std::string name = "vertex " + std::to_string(points.size());
      if (t.size() < 4) lines.fail(name + " has fewer than 3 coordinates");
      if (t.size() > 8) lines.fail(name + " has more than 7 numbers (x y z, then w or a colour)");
      double c[3];
      for (int k = 0; k < 3; ++k) c[k] = finite_number(lines, t[k + 1], name);
      for (std::size_t k = 4; k < t.size(); ++k) finite_number(lines, t[k], name);
      points.emplace_back(c[0], c[1], c[2]);
    } else if (t[0] == "f" || t[0] == "fo") { // fo: the old name of f
      const std::string name = "face " + std::to_string(faces.size());
      if (t.size() < 4) lines.fail(name + " has fewer than 3 vertices");
      std::vector<std::size_t> face;
      for (std::size_t k = 1; k < t.size(); ++k) {
        const std::string index = t[k].substr(0, t[k].find('/'));
        char* end = nullptr;
        errno = 0;
        const long long i = std::strtoll(index.c_str(), &end, 10);
        if (index.empty() || end != index.c_str() + index.size())
          lines.fail(name + ": " + quoted(t[k]) + " is not a vertex index (a whole number, then perhaps /texture/normal)");
        const long long limit = std::numeric_limits<std::uint32_t>::max();
        if (errno == ERANGE || i > limit || i < -limit || -i > static_cast<long long>(points.size()))
          lines.fail(name + " uses vertex " + index + ", but the file has " +
                     counted(points.size(), "vertex", "vertices") + (i < 0 ? " before it" : ""));
        if (i == 0) lines.fail(name + " uses vertex 0: OBJ indices start at 1 (and -1 is the last vertex read)");
        if (i > 0) {
          face.push_back(static_cast<std::size_t>(i - 1));
          if (static_cast<std::size_t>(i) > largest) largest = static_cast<std::size_t>(i), largest_line = lines.number;
        } else {
          face.push_back(points.size() - static_cast<std::size_t>(-i));
        }
      }
      faces.push_back(std::move(face));
      face_lines.push_back(lines.number);
    } else if (t[0] == "call") {
      lines.fail("\"call\" (the statements of another file) is not supported: merge the files");
    } else if (skipped.count(t[0]) == 0) {
      lines.fail("unknown statement " + quoted(t[0]) + " (an OBJ file has v, f, vt, vn, g, o, s, usemtl, ... lines)");
    }
  }
  if (largest > points.size()) {
    lines.number = largest_line;
    lines.fail("a face uses vertex " + std::to_string(largest) + ", but the file has " +
               counted(points.size(), "vertex", "vertices"));
  }
  return true;
}

// Where faces that are not a manifold surface fail to be one, for the message:
// the first edge with more than two faces, else the first vertex whose faces
// form separate fans (sheets meeting at a point), else the surface cannot be
// oriented.  The faces are valid: 3 or more distinct vertices of the mesh.
// `lines`: the line of each face in the file, or empty.
std::string non_manifold_place(const std::vector<std::vector<std::size_t> >& faces, std::size_t vertex_count,
                               const std::vector<std::size_t>& lines)
{
  typedef std::pair<std::size_t, std::size_t> Edge;
  std::map<Edge, std::vector<std::size_t> > edge_faces;
  std::vector<std::vector<std::size_t> > vertex_faces(vertex_count);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::size_t k = 0; k < faces[f].size(); ++k) {
      const std::size_t a = faces[f][k], b = faces[f][(k + 1) % faces[f].size()];
      edge_faces[Edge((std::min)(a, b), (std::max)(a, b))].push_back(f);
      vertex_faces[a].push_back(f);
    }
  // "faces 0, 4 and 7, on lines 10, 14 and 17": at most 4 of them.
  const auto face_list = [&](const std::vector<std::size_t>& list) {
    std::string numbers, at;
    for (std::size_t i = 0; i < list.size() && i < 4; ++i) {
      const std::string separator = i == 0 ? "" : i + 1 == list.size() ? " and " : ", ";
      numbers += separator + std::to_string(list[i]);
      if (!lines.empty()) at += separator + std::to_string(lines[list[i]]);
    }
    const std::string more = list.size() > 4 ? ", ..." : "";
    return "faces " + numbers + more + (lines.empty() ? "" : ", on lines " + at + more);
  };
  for (const auto& [edge, list] : edge_faces)
    if (list.size() > 2)
      return "edge (" + std::to_string(edge.first) + ", " + std::to_string(edge.second) + ") is shared by " +
             std::to_string(list.size()) + " faces: " + face_list(list);
  // Around a vertex, two faces are in one fan when they share an edge there:
  // the faces reached from the first through such edges are its fan.
  std::vector<bool> reached;
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::vector<std::size_t>& around = vertex_faces[v];
    if (around.size() < 2) continue;
    reached.assign(around.size(), false);
    reached[0] = true;
    stack.assign(1, 0);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const std::vector<std::size_t>& face = faces[around[i]];
      const std::size_t n = face.size(), k = std::find(face.begin(), face.end(), v) - face.begin();
      for (std::size_t w : {face[(k + 1) % n], face[(k + n - 1) % n]})
        for (std::size_t g : edge_faces.at(Edge((std::min)(v, w), (std::max)(v, w)))) {
          const std::size_t j = std::lower_bound(around.begin(), around.end(), g) - around.begin(); // sorted by face
          if (!reached[j]) reached[j] = true, stack.push_back(j);
        }
    }
    const std::size_t apart = std::find(reached.begin(), reached.end(), false) - reached.begin();
    if (apart < around.size())
      return "vertex " + std::to_string(v) + " is where separate sheets meet: no edge around it joins " +
             face_list({around[0], around[apart]});
  }
  return "the faces cannot be oriented consistently (a Moebius band or a Klein bottle)";
}

} // namespace

Mesh polygon_soup_mesh(std::vector<Kernel::Point_3> points, std::vector<std::vector<std::size_t> > faces,
                       const std::string& name, const std::string& error_prefix,
                       const std::vector<std::size_t>& face_lines)
{
  // The ASCII OFF reader checks as it reads; the binary readers and arrays do not.
  for (std::size_t v = 0; v < points.size(); ++v)
    if (!std::isfinite(points[v].x()) || !std::isfinite(points[v].y()) || !std::isfinite(points[v].z()))
      throw Usage_error(error_prefix + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  // Scales at which squared lengths and areas overflow or underflow make every
  // backend's distances meaningless: said here, naming the file.
  double low[3] = {0, 0, 0}, high[3] = {0, 0, 0}, extent = 0;
  for (std::size_t v = 0; v < points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = points[v][c];
      if (std::abs(x) > largest_mesh_coordinate)
        throw Usage_error(error_prefix + ": vertex " + std::to_string(v) + " has coordinate " +
                          number_text(x) + ", beyond 1e100 in magnitude: rescale the mesh");
      low[c] = v == 0 ? x : (std::min)(low[c], x);
      high[c] = v == 0 ? x : (std::max)(high[c], x);
    }
  for (int c = 0; c < 3; ++c) extent = (std::max)(extent, high[c] - low[c]);
  if (extent > 0 && extent < smallest_mesh_extent)
    throw Usage_error(error_prefix + ": the mesh spans " + number_text(extent) +
                      ", below 1e-100: its squared lengths and areas underflow; rescale it");
  const auto face_name = [&](std::size_t f) {
    return "face " + std::to_string(f) + (face_lines.empty() ? "" : " (line " + std::to_string(face_lines[f]) + ")");
  };
  std::vector<std::size_t> sorted;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    sorted.assign(faces[f].begin(), faces[f].end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Usage_error(error_prefix + ": " + face_name(f) + " uses a vertex twice");
    if (faces[f].size() < 3)
      throw Usage_error(error_prefix + ": " + face_name(f) + " has fewer than 3 vertices");
    for (std::size_t v : faces[f])
      if (v >= points.size())
        throw Usage_error(error_prefix + ": " + face_name(f) + " uses vertex " +
                          // a negative index in the file wraps around in the reader's unsigned type
                          (v > (std::numeric_limits<std::size_t>::max)() / 2
                               ? std::to_string(static_cast<long long>(v)) + " (negative)"
                               : std::to_string(v)) +
                          ", but the mesh has " + counted(points.size(), "vertex", "vertices"));
  }
  std::size_t corner_count = 0;
  for (const auto& face : faces) corner_count += face.size();
  if (points.size() >= (std::size_t(1) << 31) || corner_count >= (std::size_t(1) << 31))
    throw Usage_error(error_prefix + ": more vertices or face corners than a Surface_mesh holds (2^31)");
  std::optional<Mesh> mesh = oriented_manifold_mesh(points, faces);
  if (!mesh) {
    // Only a repair that keeps every vertex where it is in the file is
    // acceptable: the output names vertices by their index in the file.
    std::vector<Kernel::Point_3> oriented_points = points;
    std::vector<std::vector<std::size_t> > oriented_faces = faces;
    const bool no_duplication = CGAL::Polygon_mesh_processing::orient_polygon_soup(oriented_points, oriented_faces);
    if (no_duplication && oriented_points.size() == points.size())
      mesh = oriented_manifold_mesh(points, oriented_faces);
    if (!mesh)
      throw Usage_error(error_prefix + ": the faces do not form a manifold surface: " +
                        non_manifold_place(faces, points.size(), face_lines) +
                        "; toposig does not repair it, as a repair would renumber the vertices");
    std::cerr << "toposig: note: " << name << ": faces reoriented consistently (vertices unchanged)\n";
  }
  return std::move(*mesh);
}

Mesh read_mesh(const std::string& path)
{
  std::error_code no_throw;
  if (std::filesystem::is_directory(path, no_throw)) throw Usage_error("cannot read " + path + ": it is a directory, not a mesh file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw Usage_error("cannot open mesh file " + path + ": no such file or no permission");
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Usage_error("cannot read " + path + ": unknown mesh format \"" + ext +
                      "\" (OFF, OBJ, PLY and STL are read, chosen by the file extension)");
  if (probe.peek() == std::ifstream::traits_type::eof()) throw Usage_error("cannot read " + path + ": the file is empty");
  if (ext == "stl") check_stl_file(path, probe);
  probe.close();
  if (ext == "ply") check_ply_file(path);

  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<std::size_t> face_lines; // the line of each face, from the text readers; empty from the others
  bool ok = false;
  try {
    ok = (ext == "obj" && read_obj(path, points, faces, face_lines)) ||
         (ext == "off" && read_ascii_off(path, points, faces, face_lines)) ||
         CGAL::IO::read_polygon_soup(path, points, faces, CGAL::parameters::verbose(false));
  } catch (const Usage_error&) {
    throw; // our own readers' messages name the file already
  } catch (const std::bad_alloc&) {
    throw Usage_error("cannot read " + path + ": the file announces more elements than memory holds");
  } catch (const std::exception& e) {
    throw Usage_error("cannot read " + path + ": " + e.what());
  }
  if (!ok)
    throw Usage_error("cannot read " + path + ": not a valid " + ext + " file (truncated, malformed, or wrong counts)");
  return polygon_soup_mesh(std::move(points), std::move(faces), path, "cannot read " + path, face_lines);
}

std::string default_mesh_path()
{
  // Installed: <prefix>/bin/toposig and <prefix>/share/Topological_signatures_3/hand.off.
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if (n > 0) {
    std::string exe(buffer, static_cast<std::size_t>(n));
    const std::size_t slash = exe.find_last_of('/');
    if (slash != std::string::npos) {
      const std::string installed = exe.substr(0, slash) + "/../share/Topological_signatures_3/hand.off";
      if (file_exists(installed)) return installed;
    }
  }
  return TOPOSIG_DEFAULT_MESH;
}

} // namespace toposig

namespace toposig {

void require_vertices_and_edges(const Mesh& mesh, const std::string& path)
{
  if (mesh.number_of_vertices() == 0) throw Usage_error("the mesh " + path + " has no vertex");
  if (mesh.number_of_edges() == 0)
    throw Usage_error("the mesh " + path + " has no edges (a point set): every diagram would be the single point "
                      "(0, inf); give a surface mesh");
}

Mesh read_mesh_to_draw(const std::string& path)
{
  Mesh mesh = read_mesh(path);
  require_vertices_and_edges(mesh, path);
  if (mesh.number_of_faces() == 0) throw Usage_error(path + " has no faces to draw");
  return mesh;
}

} // namespace toposig
