// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Ply_check.h"
#include "Text_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace toposig {
namespace {

/// A property type as CGAL's reader knows it: the name it is written with, its
/// canonical name (int8 ... float64) and its size.
struct Ply_type {
  std::string written, canonical;
  std::size_t bytes = 0;
  bool is_float() const { return canonical[0] == 'f'; }
  bool is_signed() const { return canonical[0] == 'i'; }
};

struct Ply_property {
  std::string name;
  Ply_type type;       // of the value, or of the items of a list
  bool list = false;
  Ply_type count_type; // of a list's size
};

struct Ply_element {
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
  /// The first property of that name: the one CGAL's reader takes.
  const Ply_property* find(const std::string& property) const
  {
    for (const Ply_property& p : properties)
      if (p.name == property) return &p;
    return nullptr;
  }
  bool has(const std::string& property, const char* canonical, bool list) const
  {
    const Ply_property* p = find(property);
    return p != nullptr && p->list == list && p->type.canonical == canonical;
  }
};

class Ply_checker
{
public:
  explicit Ply_checker(const std::string& path) : path_(path) {}

  void check()
  {
    std::ifstream in(path_, std::ios::binary | std::ios::ate);
    const unsigned long long file_size = static_cast<unsigned long long>(in.tellg());
    in.seekg(0);
    read_header(in);
    unsigned long long announced = 0; // saturated: a sum that wraps around would pass the check
    for (const Ply_element& e : elements_)
      announced = e.count > std::numeric_limits<unsigned long long>::max() - announced
                      ? std::numeric_limits<unsigned long long>::max()
                      : announced + e.count;
    refuse_more_elements_than_bytes(path_, announced, file_size);
    for (const Ply_element& e : elements_) check_properties(e);
    data_bytes_ = bytes_left(in);
    if (format_ == "ascii") check_ascii_data(in);
    else check_binary_data(in, format_ == "binary_little_endian");
  }

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    throw Usage_error("cannot read " + path_ + " (PLY): " + what);
  }

  Ply_type type_of(const std::string& written) const
  {
    static const char* const names[][2] = {{"char", "int8"},     {"uchar", "uint8"}, {"short", "int16"},
                                           {"ushort", "uint16"}, {"int", "int32"},   {"uint", "uint32"},
                                           {"float", "float32"}, {"double", "float64"}};
    for (const auto& n : names)
      if (written == n[0] || written == n[1]) {
        const std::string canonical = n[1];
        return Ply_type{written, canonical, std::stoul(canonical.substr(canonical.find_first_of("0123456789"))) / 8};
      }
    fail("unknown property type " + quoted(written));
  }

  // Line by line as CGAL's PLY_reader::init(): "ply", then the format line, then
  // elements, properties and comments up to end_header.
  void read_header(std::istream& in)
  {
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
      std::istringstream words(line);
      const std::string where = "line " + std::to_string(number) + " of the header";
      if (number == 1) {
        std::string signature;
        if (starts_with_byte_order_mark(line))
          fail("the file starts with a UTF-8 byte order mark before \"ply\", which CGAL's reader does not skip: remove it");
        if (!(words >> signature) || signature != "ply") fail("the first line is not \"ply\"");
        continue;
      }
      if (number == 2) {
        std::string tag, version;
        if (!(words >> tag >> format_ >> version)) fail(where + " is not a format line");
        if (format_ != "ascii" && format_ != "binary_little_endian" && format_ != "binary_big_endian")
          fail("unknown format " + quoted(format_));
        continue;
      }
      std::string keyword;
      if (!(words >> keyword)) fail(where + " is empty");
      if (keyword == "end_header") {
        header_lines_ = number;
        return;
      }
      if (keyword == "element") {
        Ply_element e;
        std::string count;
        // Read as a string: ">>" into an unsigned count takes "-1" for 2^64 - 1.
        if (!(words >> e.name >> count) || count.find_first_not_of("0123456789") != std::string::npos)
          fail("the count of the element " + quoted(e.name) + " is not a whole number (" + quoted(count) + ")");
        errno = 0;
        e.count = std::strtoull(count.c_str(), nullptr, 10);
        if (errno == ERANGE) e.count = std::numeric_limits<unsigned long long>::max();
        elements_.push_back(e);
      } else if (keyword == "property") {
        // CGAL's reader would add it to the last element of an empty list.
        if (elements_.empty()) fail("a property line comes before any element line");
        Ply_property p;
        std::string type;
        if (!(words >> type >> p.name)) fail(where + ": a property needs a type and a name");
        if (type == "list") {
          std::string item_type;
          p.list = true;
          p.count_type = type_of(p.name);
          if (!(words >> item_type >> p.name)) fail(where + ": a list needs a size type, an item type and a name");
          if (p.count_type.is_float()) fail("the size of the list " + quoted(p.name) + " is of type " + p.count_type.written);
          p.type = type_of(item_type);
        } else {
          p.type = type_of(type);
        }
        elements_.back().properties.push_back(p);
      }
    }
    fail("the header has no end_header line (truncated?)");
  }

  // What CGAL/IO/PLY.h reads of the vertices, faces and halfedges, by name and
  // type, without checking the type first.
  void check_properties(const Ply_element& e) const
  {
    // A property of that name, if any, is a number of one of those types.
    auto require = [&](const char* name, std::initializer_list<const char*> canonicals, const char* wanted) {
      const Ply_property* p = e.find(name);
      if (p == nullptr) return;
      for (const char* canonical : canonicals)
        if (!p->list && p->type.canonical == canonical) return;
      fail("the " + e.name + " property " + quoted(name) + " is " + (p->list ? "a list of " : "of type ") + p->type.written +
           "; CGAL's reader takes " + wanted);
    };
    const bool vertex = e.name == "vertex" || e.name == "vertices", face = e.name == "face" || e.name == "faces";
    if (vertex || face) { // colours are read when red, green and blue (or r, g, b) are all uchar
      const bool colors = (e.has("red", "uint8", false) || e.has("r", "uint8", false)) &&
                          (e.has("green", "uint8", false) || e.has("g", "uint8", false)) &&
                          (e.has("blue", "uint8", false) || e.has("b", "uint8", false));
      static const char* const long_tags[] = {"red", "green", "blue"}, * const short_tags[] = {"r", "g", "b"};
      const char* const* tags = e.has("red", "uint8", false) ? long_tags : short_tags;
      if (colors)
        for (int c = 0; c < 3; ++c) require(tags[c], {"uint8"}, "uchar colours");
    }
    if (vertex)
      for (const char* c : {"x", "y", "z"}) {
        if (e.find(c) == nullptr) fail("the " + e.name + " element has no property " + quoted(c));
        require(c, {"float32", "float64"}, "float or double coordinates");
      }
    if (face && !e.has("vertex_indices", "int32", true) && !e.has("vertex_indices", "uint32", true) &&
        !e.has("vertex_index", "int32", true) && !e.has("vertex_index", "uint32", true))
      fail("the " + e.name + " element has no list of int or uint named vertex_indices (or vertex_index)");
    if (e.name == "halfedge") {
      require("source", {"uint32"}, "uint vertex indices");
      require("target", {"uint32"}, "uint vertex indices");
    }
  }

  void refuse_huge_list(unsigned long long size) const
  {
    fail("a list size (" + std::to_string(size) + ") is more than the rest of the file can hold (truncated or corrupt)");
  }

  // Every value as a whitespace-separated token that CGAL's reader takes whole
  // (its floats: sign, digits, '.', 'e', as CGAL::IO::iformat reads them): then
  // its reads and these tokens stay in step, and none of its reads fails in the
  // middle of a list.
  // Each element on a line of its own, as ASCII PLY has them: CGAL's reader
  // reads words, not lines, so a value missing or too many on one line would
  // shift every value after it, to a message far from the line at fault.
  void check_ascii_data(std::istream& in) const
  {
    std::string line, token;
    std::size_t line_number = header_lines_;
    std::istringstream words;
    auto next_line = [&]() { // the next line with a word
      while (std::getline(in, line)) {
        ++line_number;
        if (line.find_first_not_of(" \t\r") != std::string::npos) {
          words.clear();
          words.str(line);
          return true;
        }
      }
      return false;
    };
    // The value of the next token; `size`: a list size, which cannot be negative.
    auto next = [&](const Ply_element& e, unsigned long long item, const Ply_property& p, const Ply_type& type,
                    bool size) {
      // Built only on failure: this runs for every value of the file.
      auto refuse = [&](const std::string& what) {
        fail("line " + std::to_string(line_number) + ": the property " + quoted(p.name) + " of " + e.name + " " +
             std::to_string(item) + " is " + quoted(token) + ", " + what);
      };
      if (!(words >> token))
        fail("line " + std::to_string(line_number) + ": " + e.name + " " + std::to_string(item) +
             " ends before its property " + quoted(p.name) + " (one element per line in ASCII PLY)");
      const std::size_t start = token[0] == '+' || token[0] == '-' ? 1 : 0;
      char* end = nullptr;
      if (type.is_float()) {
        if (token.size() == start || token.find_first_not_of("0123456789.eE+-", start) != std::string::npos)
          refuse("not a decimal number");
        // CGAL's reader fails on a value beyond the type (which it reads as such).
        const double v = type.bytes == 4 ? std::strtof(token.c_str(), &end) : std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size()) refuse("not a decimal number");
        if (!std::isfinite(v)) refuse("out of the range of " + type.written);
        return 0ULL;
      }
      if (token.size() == start || token.find_first_not_of("0123456789", start) != std::string::npos)
        refuse("not a whole number");
      const int bits = static_cast<int>(8 * type.bytes);
      errno = 0;
      if (token[0] == '-') {
        const long long v = std::strtoll(token.c_str(), nullptr, 10);
        if (errno == ERANGE || !type.is_signed() || v < -(1LL << (bits - 1))) refuse("out of the range of " + type.written);
        if (size && v != 0) fail("a list size is negative (" + token.substr(0, 40) + ")");
        return 0ULL;
      }
      const unsigned long long v = std::strtoull(token.c_str(), nullptr, 10);
      if (errno == ERANGE || v > (type.is_signed() ? (1ULL << (bits - 1)) - 1 : (1ULL << (bits - 1) << 1) - 1))
        refuse("out of the range of " + type.written);
      return v;
    };
    for (const Ply_element& e : elements_)
      for (unsigned long long r = 0; r < e.count && !e.properties.empty(); ++r) {
        if (!next_line()) fail("the file ends before " + e.name + " " + std::to_string(r) + " (truncated)");
        for (const Ply_property& p : e.properties) {
          if (!p.list) {
            next(e, r, p, p.type, false);
            continue;
          }
          const unsigned long long size = next(e, r, p, p.count_type, true);
          if (size > data_bytes_ / 2) refuse_huge_list(size);
          for (unsigned long long i = 0; i < size; ++i) next(e, r, p, p.type, false);
        }
        if (words >> token)
          fail("line " + std::to_string(line_number) + ": " + e.name + " " + std::to_string(r) +
               " has more values than its " + counted(e.properties.size(), "property", "properties") +
               " (one element per line in ASCII PLY)");
      }
    if (next_line())
      fail("line " + std::to_string(line_number) + ": data after the elements the header announces (wrong counts in "
           "the header?)");
  }

  void check_binary_data(std::istream& in, bool little_endian) const
  {
    std::vector<unsigned char> data(static_cast<std::size_t>(data_bytes_));
    in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
    std::size_t at = 0;
    auto truncated = [&](const Ply_element& e, unsigned long long item) {
      fail("the file ends in " + e.name + " " + std::to_string(item) + " (truncated)");
    };
    for (const Ply_element& e : elements_)
      for (unsigned long long r = 0; r < e.count; ++r)
        for (const Ply_property& p : e.properties) {
          if (!p.list) {
            if (p.type.bytes > data.size() - at) truncated(e, r);
            at += p.type.bytes;
            continue;
          }
          const std::size_t n = p.count_type.bytes;
          if (n > data.size() - at) truncated(e, r);
          unsigned long long size = 0;
          for (std::size_t b = 0; b < n; ++b)
            size |= static_cast<unsigned long long>(data[at + (little_endian ? b : n - 1 - b)]) << (8 * b);
          if (p.count_type.is_signed() && (size >> (8 * n - 1)) != 0) fail("a list size is negative");
          at += n;
          if (size > data.size() || size * p.type.bytes > data.size() - at) refuse_huge_list(size);
          at += static_cast<std::size_t>(size * p.type.bytes);
        }
    // Bytes left are elements the header does not count (a face count too small
    // would drop faces without a word), but for a line end after the data: no
    // element takes 2 bytes.
    const std::size_t left = data.size() - at;
    const bool line_end = (left == 1 && data[at] == '\n') || (left == 2 && data[at] == '\r' && data[at + 1] == '\n');
    if (left > 0 && !line_end)
      fail(counted(left, "byte", "bytes") + " after the elements the header announces (a count too small in the header?)");
  }

  std::string path_, format_;
  std::vector<Ply_element> elements_;
  unsigned long long data_bytes_ = 0;
  std::size_t header_lines_ = 0;
};

} // namespace

void check_ply_file(const std::string& path) { Ply_checker(path).check(); }

} // namespace toposig
