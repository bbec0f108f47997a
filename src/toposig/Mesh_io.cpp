// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Mesh_io.h"
#include "Command_line.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace toposig {

namespace {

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

} // namespace

Mesh read_mesh(const std::string& path)
{
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw Usage_error("cannot open mesh file " + path + ": no such file or no permission");
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Usage_error("cannot read " + path + ": unknown mesh format \"" + ext +
                      "\" (OFF, OBJ, PLY and STL are read, chosen by the file extension)");
  if (probe.peek() == std::ifstream::traits_type::eof()) throw Usage_error("cannot read " + path + ": the file is empty");
  probe.close();

  Mesh mesh;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_mesh(path, mesh, CGAL::parameters::verbose(false));
  } catch (const std::bad_alloc&) {
    throw Usage_error("cannot read " + path + ": the file announces more elements than memory holds");
  } catch (const std::exception& e) {
    throw Usage_error("cannot read " + path + ": " + e.what());
  }
  if (!ok)
    throw Usage_error("cannot read " + path + ": not a valid " + ext +
                      " polygon mesh (truncated, malformed, or faces that cannot be made into a mesh)");
  return mesh;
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

std::string mesh_path_argument(const Command_line& cl)
{
  if (cl.positional().size() > 1) throw Usage_error("more than one mesh given (see --help)");
  return cl.positional().empty() ? default_mesh_path() : cl.positional()[0];
}

} // namespace toposig
