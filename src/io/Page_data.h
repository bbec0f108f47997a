// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_PAGE_DATA_H
#define TOPOSIG_PAGE_DATA_H

// Binary data in little-endian order (the arrays of a self-contained HTML
// page, as base64 inside JSON; the chunks of a checkpoint), JSON strings safe
// inside a <script> element, and text escaped for HTML and XML (SVG).

#include <cstdint>
#include <string>
#include <vector>

namespace toposig {

/// Bytes of numbers in little-endian order, whatever the machine's, so that a
/// page's typed arrays read them back on any browser.
class Little_endian_bytes
{
  std::vector<unsigned char> m_bytes;
  void append_bits(std::uint64_t bits, int bytes);

public:
  void append_byte(unsigned char x) { m_bytes.push_back(x); }
  void append_uint32(std::uint32_t x) { append_bits(x, 4); }
  void append_uint64(std::uint64_t x) { append_bits(x, 8); }
  void append_float32(float x);
  void append_float64(double x);
  std::size_t size() const { return m_bytes.size(); }
  const std::vector<unsigned char>& bytes() const { return m_bytes; }
  /// The bytes in base64 (RFC 4648, with padding).
  std::string base64() const;
};

/// `text` as a JSON string, quotes included; `<` is written `\u003c`, so that
/// no `</script>` ends the element that holds the JSON.
std::string json_string(const std::string& text);

/// `text` for HTML or XML (SVG) text or an attribute value: `&`, `<`, `>` and
/// `"` as entities.
std::string xml_escaped(const std::string& text);

/// `page` with each `@NAME@` replaced by `values[NAME]` (in one pass: a value
/// is never searched for markers); throws std::logic_error for a marker
/// without a value.
std::string fill_template(const std::string& page,
                          const std::vector<std::pair<std::string, const std::string*> >& values);

} // namespace toposig

#endif // TOPOSIG_PAGE_DATA_H
