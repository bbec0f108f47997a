// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Page_data.h"

#include <cstring>
#include <stdexcept>

namespace toposig {

void Little_endian_bytes::append_bits(std::uint64_t bits, int bytes)
{
  for (int i = 0; i < bytes; ++i) m_bytes.push_back(static_cast<unsigned char>(bits >> (8 * i)));
}

void Little_endian_bytes::append_float32(float x)
{
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  append_bits(bits, 4);
}

void Little_endian_bytes::append_float64(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  append_bits(bits, 8);
}

std::string Little_endian_bytes::base64() const
{
  static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((m_bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < m_bytes.size(); i += 3) {
    const std::uint32_t group = (m_bytes[i] << 16) | (m_bytes[i + 1] << 8) | m_bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += alphabet[(group >> (6 * k)) & 63];
  }
  const std::size_t rest = m_bytes.size() - i;
  if (rest > 0) {
    const std::uint32_t group = (m_bytes[i] << 16) | (rest == 2 ? m_bytes[i + 1] << 8 : 0);
    out += alphabet[(group >> 18) & 63];
    out += alphabet[(group >> 12) & 63];
    out += rest == 2 ? alphabet[(group >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string json_string(const std::string& text)
{
  static const char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == '<') {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string xml_escaped(const std::string& text)
{
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string fill_template(const std::string& page,
                          const std::vector<std::pair<std::string, const std::string*> >& values)
{
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = page.find('@', at);
    if (open == std::string::npos) break;
    const std::size_t close = page.find('@', open + 1);
    if (close == std::string::npos) break;
    const std::string name = page.substr(open + 1, close - open - 1);
    const std::string* value = nullptr;
    for (const auto& v : values)
      if (v.first == name) value = v.second;
    if (value == nullptr) throw std::logic_error("the page template has a marker @" + name + "@ without a value");
    out.append(page, at, open - at);
    out += *value;
    at = close + 1;
  }
  out.append(page, at, std::string::npos);
  return out;
}

} // namespace toposig
