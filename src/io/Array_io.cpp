// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Array_io.h"
#include "Text_input.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace toposig {

namespace {

// Byte by byte, so that the files are little-endian whatever the host is.
void put_uint(std::ostream& out, std::uint64_t bits, int bytes)
{
  for (int i = 0; i < bytes; ++i) out.put(static_cast<char>((bits >> (8 * i)) & 0xFF));
}

void put_double(std::ostream& out, double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  put_uint(out, bits, 8);
}

void put_int32(std::ostream& out, std::size_t i)
{
  if (i > static_cast<std::size_t>((std::numeric_limits<std::int32_t>::max)()))
    throw std::runtime_error("too many vertices for a PLY file with int indices");
  put_uint(out, static_cast<std::uint64_t>(i), 4);
}

} // namespace

// Viridis (perceptually uniform, readable in grey and by colour-blind eyes),
// approximated by linear interpolation between five of its colours.
Rgb viridis(double t)
{
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = (std::min)(1.0, (std::max)(0.0, t)) * 4;
  const int i = (std::min)(3, static_cast<int>(t));
  const double w = t - i;
  unsigned char c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<unsigned char>(std::lround(stops[i][k] * (1 - w) + stops[i + 1][k] * w));
  return {c[0], c[1], c[2]};
}

namespace {

// Magic, version, header length and the header of a float64 C-order matrix.
void write_npy_header(std::ostream& out, std::size_t rows, std::size_t columns)
{
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                       std::to_string(columns) + "), }";
  // Magic (6) + version (2) + length (2) + header, padded with spaces and ended
  // by a newline to a multiple of 64 bytes, as format 1.0 asks.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  if (header.size() > 65535) throw std::runtime_error("NPY header too long");
  out.write("\x93NUMPY\x01\x00", 8);
  put_uint(out, header.size(), 2);
  out << header;
}

} // namespace

void write_npy(std::ostream& out, const std::vector<const std::vector<double>*>& rows, std::size_t columns)
{
  write_npy_header(out, rows.size(), columns);
  for (const std::vector<double>* row : rows)
    for (std::size_t k = 0; k < columns; ++k) put_double(out, (*row)[k]);
}

void write_npy(std::ostream& out, const std::vector<double>& values, std::size_t columns)
{
  if (columns == 0 ? !values.empty() : values.size() % columns != 0)
    throw std::invalid_argument("NPY matrix: " + std::to_string(values.size()) + " values do not fill rows of " +
                                std::to_string(columns));
  write_npy_header(out, columns == 0 ? 0 : values.size() / columns, columns);
  for (double v : values) put_double(out, v);
}

void write_ply(std::ostream& out, const Mesh& mesh, const std::vector<std::vector<double> >& values,
               std::size_t columns, std::size_t color_by)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const std::vector<double>& row : values)
    if (!row.empty() && std::isfinite(row[color_by])) {
      low = (std::min)(low, row[color_by]);
      high = (std::max)(high, row[color_by]);
    }

  out << "ply\nformat binary_little_endian 1.0\n"
      << "comment toposig signatures: s0..s" << columns - 1 << " (nan: not a base vertex), colour from s" << color_by
      << " over [" << low << ", " << high << "]\n"
      << "element vertex " << mesh.number_of_vertices() << '\n'
      << "property double x\nproperty double y\nproperty double z\n";
  for (std::size_t k = 0; k < columns; ++k) out << "property double s" << k << '\n';
  out << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << mesh.number_of_faces() << '\n'
      << "property list uchar int vertex_indices\nend_header\n";

  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    for (int c = 0; c < 3; ++c) put_double(out, p[c]);
    const std::vector<double>& row = values[std::size_t(v)];
    for (std::size_t k = 0; k < columns; ++k) put_double(out, row.empty() ? nan : row[k]);
    Rgb colour = {128, 128, 128};
    if (!row.empty() && std::isfinite(row[color_by]))
      colour = viridis(high > low ? (row[color_by] - low) / (high - low) : 0.5);
    out.put(static_cast<char>(colour.r)).put(static_cast<char>(colour.g)).put(static_cast<char>(colour.b));
  }
  for (auto f : mesh.faces()) {
    const std::size_t degree = mesh.degree(f);
    if (degree > 255) throw std::runtime_error("a face has more than 255 vertices, more than PLY's uchar count holds");
    out.put(static_cast<char>(degree));
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) put_int32(out, std::size_t(v));
  }
}

std::vector<double> read_npy_matrix(const std::string& path, std::size_t& rows, std::size_t& columns)
{
  std::ifstream in = open_input_file(path, "NPY", true);
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0)
    throw Usage_error(path + ": not an NPY file");
  std::size_t header_length = 0;
  if (magic[6] == 1) {
    unsigned char b[2];
    if (!in.read(reinterpret_cast<char*>(b), 2)) throw Usage_error(path + ": truncated NPY header");
    header_length = b[0] | (std::size_t(b[1]) << 8);
  } else if (magic[6] == 2 || magic[6] == 3) {
    unsigned char b[4];
    if (!in.read(reinterpret_cast<char*>(b), 4)) throw Usage_error(path + ": truncated NPY header");
    header_length = b[0] | (std::size_t(b[1]) << 8) | (std::size_t(b[2]) << 16) | (std::size_t(b[3]) << 24);
  } else {
    throw Usage_error(path + ": unknown NPY version");
  }
  if (header_length > 65536) throw Usage_error(path + ": NPY header too long");
  std::string header(header_length, ' ');
  if (!in.read(&header[0], static_cast<std::streamsize>(header_length))) throw Usage_error(path + ": truncated NPY header");
  if (header.find("'descr': '<f8'") == std::string::npos) throw Usage_error(path + ": NPY data is not float64 little-endian");
  if (header.find("'fortran_order': False") == std::string::npos) throw Usage_error(path + ": NPY data is not in C order");
  const std::size_t shape = header.find("'shape': (");
  if (shape == std::string::npos) throw Usage_error(path + ": NPY header without a shape");
  std::istringstream dims(header.substr(shape + 10));
  long long r = -1, c = -1;
  char comma = 0;
  char close = 0;
  if (!(dims >> r >> comma) || comma != ',' || !(dims >> c) || r < 0 || c < 0 || !(dims >> close) ||
      (close != ')' && !(close == ',' && dims >> close && close == ')')))
    throw Usage_error(path + ": NPY array is not two-dimensional");
  rows = static_cast<std::size_t>(r);
  columns = static_cast<std::size_t>(c);
  if (columns != 0 && rows > (std::size_t(1) << 34) / columns) throw Usage_error(path + ": NPY array too large");
  // The data must be exactly what the shape announces, checked before allocating.
  const unsigned long long left = bytes_left(in);
  if (rows * columns * 8 > left) throw Usage_error(path + ": NPY data shorter than its shape");
  if (rows * columns * 8 < left) throw Usage_error(path + ": NPY data longer than its shape");
  std::vector<double> values(rows * columns);
  for (double& x : values) {
    unsigned char b[8];
    if (!in.read(reinterpret_cast<char*>(b), 8)) throw Usage_error(path + ": NPY data shorter than its shape");
    std::uint64_t bits = 0;
    for (int i = 7; i >= 0; --i) bits = (bits << 8) | b[i];
    std::memcpy(&x, &bits, 8);
  }
  return values;
}

} // namespace toposig
