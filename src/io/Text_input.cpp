// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Text_input.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <iostream>
#include <fstream>
#include <limits>
#include <sstream>

namespace toposig {

unsigned long long bytes_left(std::istream& in)
{
  const std::streampos here = in.tellg();
  if (here == std::streampos(-1)) return 0;
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  return end > here ? static_cast<unsigned long long>(end - here) : 0;
}

void refuse_more_elements_than_bytes(const std::string& path, unsigned long long announced, unsigned long long size)
{
  if (announced > size)
    throw Usage_error("cannot read " + path + ": the header announces " + std::to_string(announced) +
                      " elements, more than the " + std::to_string(size) + " bytes of the file can hold (truncated or corrupt)");
}

std::string hex_byte(unsigned char byte)
{
  static const char hex[] = "0123456789abcdef";
  return {hex[byte >> 4], hex[byte & 15]};
}

std::string printable(const std::string& text)
{
  std::string shown;
  shown.reserve(text.size());
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && byte != '\n') || byte == 0x7f) {
      shown += "\\x" + hex_byte(byte);
    } else {
      shown += c;
    }
  }
  return shown;
}

std::string quoted(const std::string& word)
{
  const std::size_t longest = 40;
  if (word.size() <= longest) return "\"" + word + "\"";
  std::size_t cut = longest;
  while (cut > 0 && (static_cast<unsigned char>(word[cut]) & 0xc0) == 0x80) --cut; // inside a UTF-8 character
  return "\"" + word.substr(0, cut) + "...\"";
}

bool starts_with_byte_order_mark(const std::string& text) { return text.compare(0, 3, "\xEF\xBB\xBF") == 0; }

std::string counted(unsigned long long n, const std::string& singular, const std::string& plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

long long parse_integer(const std::string& text, const std::string& what)
{
  if (text.empty()) throw Usage_error(what + " is empty, a whole number was expected");
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (errno == ERANGE || end == text.c_str() || *end != '\0')
    throw Usage_error(what + " must be a whole number, not \"" + text + "\"");
  return v;
}

std::vector<std::string> comma_separated_items(const std::string& text)
{
  std::vector<std::string> items;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

std::vector<std::size_t> parse_index_list(const std::string& text, std::size_t limit, const std::string& what)
{
  std::vector<std::size_t> result;
  for (const std::string& item : comma_separated_items(text)) {
    if (item.empty() && !text.empty())
      throw Usage_error(what + ": \"" + text + "\" has an empty item (a comma too many?)");
    const std::size_t dash = item.find('-', 1);
    long long first, last;
    if (dash != std::string::npos) {
      first = parse_integer(item.substr(0, dash), what);
      last = parse_integer(item.substr(dash + 1), what);
    } else {
      first = last = parse_integer(item, what);
    }
    if (first < 0 || last < first)
      throw Usage_error(what + ": \"" + item + "\" is not a vertex index or an increasing range");
    if (static_cast<unsigned long long>(last) >= limit)
      throw Usage_error(what + ": vertex index " + std::to_string(last) + " is out of range (the mesh has " +
                        std::to_string(limit) + " vertices, indices 0 to " +
                        (limit ? std::to_string(limit - 1) : std::string("none")) + ")");
    for (long long v = first; v <= last; ++v) result.push_back(static_cast<std::size_t>(v));
  }
  return result;
}

std::ifstream open_input_file(const std::string& path, const std::string& kind, bool binary)
{
  std::error_code no_throw;
  if (std::filesystem::is_directory(path, no_throw))
    throw Usage_error("cannot open " + kind + " file " + path + ": it is a directory");
  std::ifstream in(path, binary ? std::ios::in | std::ios::binary : std::ios::in);
  if (!in) throw Usage_error("cannot open " + kind + " file " + path + ": no such file or no permission");
  return in;
}

void for_each_line_word(const std::string& path, const std::string& kind,
                        const std::function<void(const std::string& word, const std::string& where)>& use)
{
  std::ifstream in = open_input_file(path, kind);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string word, more;
    if (!(words >> word)) continue;
    const std::string where = path + " line " + std::to_string(number);
    if (words >> more) throw Usage_error(where + ": \"" + word + ' ' + more + "\": one value per line expected");
    use(word, where);
  }
  if (in.bad()) throw Usage_error("cannot read " + kind + " file " + path + ": read error");
}

std::vector<long long> read_numbers_per_line(const std::string& path, const std::string& kind, const std::string& what,
                                             long long low, long long high)
{
  std::vector<long long> values;
  for_each_line_word(path, kind, [&](const std::string& word, const std::string& where) {
    std::size_t used = 0;
    long long value = 0;
    try {
      value = std::stoll(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || value < low || value > high)
      throw Usage_error(where + ": " + quoted(word) + " is not a " + what + " (a whole number from " + std::to_string(low) +
                        " to " + std::to_string(high) + ")");
    values.push_back(value);
  });
  return values;
}

std::vector<std::size_t> read_vertex_map(const std::string& path, std::size_t source_vertices,
                                         std::size_t target_vertices)
{
  if (target_vertices == 0) throw Usage_error("the target mesh has no vertex");
  const std::vector<long long> map =
      read_numbers_per_line(path, "map", "target vertex index", 0, static_cast<long long>(target_vertices) - 1);
  if (map.size() != source_vertices)
    throw Usage_error(path + " has " + std::to_string(map.size()) + " lines for the " +
                      std::to_string(source_vertices) + " source vertices");
  return std::vector<std::size_t>(map.begin(), map.end());
}

std::vector<std::size_t> read_index_file(const std::string& path, std::size_t limit)
{
  std::vector<std::size_t> result;
  for_each_line_word(path, "vertex", [&](const std::string& item, const std::string& where) {
    // One line is a one-item index list: same checks and messages as --vertices.
    if (item.find_first_of(",-") != std::string::npos)
      throw Usage_error(where + ": \"" + item + "\" is not one vertex index");
    for (std::size_t i : parse_index_list(item, limit, where)) result.push_back(i);
  });
  if (result.empty()) throw Usage_error("vertex file " + path + " lists no vertex");
  return result;
}

} // namespace toposig
