// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Shape_cache.h"

#include "Array_io.h"
#include "Output_file.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3/internal/fnv1a.h>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace toposig {

namespace fs = std::filesystem;

Shape_cache::Shape_cache(const std::string& dir, const std::string& mesh_path) : m_dir(dir), m_mesh(mesh_path)
{
  if (m_dir.empty()) return;
  std::error_code error;
  fs::create_directories(m_dir, error);
  if (error) throw Usage_error("cannot create the cache folder " + m_dir + ": " + error.message());
}

std::string Shape_cache::file_of(const std::string& key) const
{
  std::error_code error;
  const fs::path absolute = fs::absolute(m_mesh, error);
  std::ostringstream text;
  text << absolute.string() << '\n' << fs::file_size(m_mesh, error) << '\n';
  const auto time = fs::last_write_time(m_mesh, error);
  text << (error ? 0 : time.time_since_epoch().count()) << '\n' << key;
  const std::string name =
      fs::path(m_mesh).stem().string() + '-' + CGAL::Topological_signatures_3::internal::fnv1a_hex(text.str()) + ".npy";
  return (fs::path(m_dir) / name).string();
}

bool Shape_cache::find_any(const std::string& key, std::vector<double>& values, std::size_t& rows,
                           std::size_t& columns) const
{
  if (m_dir.empty()) return false;
  const std::string path = file_of(key);
  if (!fs::exists(path)) return false;
  try {
    values = read_npy_matrix(path, rows, columns);
  } catch (const Usage_error&) {
    return false; // a damaged file is a miss (recomputed and rewritten), not an error
  }
  for (double x : values)
    if (!std::isfinite(x)) return false;
  return true;
}

bool Shape_cache::find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values) const
{
  std::size_t r = 0, c = 0;
  return find_any(key, values, r, c) && r == rows && c == columns;
}

void Shape_cache::store(const std::string& key, std::size_t columns, const std::vector<double>& values) const
{
  if (m_dir.empty()) return;
  Output_file out(file_of(key));
  write_npy(out.stream(), values, columns);
  out.commit();
}

} // namespace toposig
