// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// In the spirit of the paper's Figure 9: one signature component on several
// poses of a TOSCA class, compared at ground-truth corresponding points.  The
// signature is intrinsic, so an isometric change of pose should change it little
// compared with how much it varies over the shape.
//
// usage: pose_stability_tosca TOSCA_DIR CLASS [--component K] [--dim D]
//   TOSCA_DIR holds CLASS<i>.off and corres/CLASS<i>.vts (1-based vertex ids,
//   line k of every file of a class being the same point), as
//   the TOSCA remeshed to 5,000 vertices does.  The data is not part of the package.

#include <CGAL/Topological_signatures_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace TS = CGAL::Topological_signatures_3;

namespace {

std::vector<std::string> poses_of(const std::string& dir, const std::string& name)
{
  std::vector<std::string> poses;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string f = e->d_name;
      if (f.size() > name.size() + 4 && f.compare(0, name.size(), name) == 0 &&
          f.compare(f.size() - 4, 4, ".off") == 0 && std::isdigit(static_cast<unsigned char>(f[name.size()])))
        poses.push_back(f.substr(0, f.size() - 4));
    }
    closedir(d);
  }
  std::sort(poses.begin(), poses.end());
  return poses;
}

std::vector<std::size_t> read_vts(const std::string& path, std::size_t n)
{
  std::ifstream in(path);
  std::vector<std::size_t> ids;
  long long id;
  while (in >> id) {
    if (id < 1 || static_cast<std::size_t>(id) > n) {
      std::cerr << path << ": vertex id " << id << " out of range\n";
      std::exit(1);
    }
    ids.push_back(static_cast<std::size_t>(id - 1));
  }
  return ids;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 3) {
    std::cerr << "usage: pose_stability_tosca TOSCA_DIR CLASS [--component K] [--dim D]\n";
    return 2;
  }
  const std::string dir = argv[1], name = argv[2];
  std::size_t component = 0, dim = 10;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--component") component = std::stoul(argv[i + 1]);
    else if (std::string(argv[i]) == "--dim") dim = std::stoul(argv[i + 1]);
  }
  if (component >= dim) {
    std::cerr << "--component must be below --dim\n";
    return 2;
  }
  const auto poses = poses_of(dir, name);
  if (poses.size() < 2) {
    std::cerr << "fewer than two poses of " << name << " in " << dir << "\n";
    return 1;
  }

  // values[p][k]: the component at ground-truth point k on pose p.
  std::vector<std::vector<double> > values;
  std::vector<double> spread;
  for (const std::string& pose : poses) {
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(dir + "/" + pose + ".off", mesh)) {
      std::cerr << "cannot read " << pose << "\n";
      return 1;
    }
    std::vector<std::vector<double> > sig(mesh.number_of_vertices());
    TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
        mesh, boost::make_iterator_property_map(sig.begin(), get(boost::vertex_index, mesh)),
        TS::parameters::signature_dimension(dim));
    // Spread of the component over the shape: its standard deviation.
    double mean = 0, square = 0;
    for (const auto& s : sig) mean += s[component] / sig.size();
    for (const auto& s : sig) square += (s[component] - mean) * (s[component] - mean) / sig.size();
    spread.push_back(std::sqrt(square));
    std::vector<double> at_points;
    for (std::size_t v : read_vts(dir + "/corres/" + pose + ".vts", mesh.number_of_vertices()))
      at_points.push_back(sig[v][component]);
    values.push_back(at_points);
    std::printf("%-12s %6zu vertices, component s%zu: standard deviation over the shape %.5f\n", pose.c_str(),
                static_cast<std::size_t>(mesh.number_of_vertices()), component, spread.back());
  }

  std::printf("\nmean |s%zu(pose A) - s%zu(pose B)| at corresponding points, and its ratio to the spread:\n", component,
              component);
  double worst = 0;
  for (std::size_t a = 0; a < poses.size(); ++a)
    for (std::size_t b = a + 1; b < poses.size(); ++b) {
      const std::size_t m = std::min(values[a].size(), values[b].size());
      double diff = 0;
      for (std::size_t k = 0; k < m; ++k) diff += std::abs(values[a][k] - values[b][k]) / m;
      const double ratio = diff / (0.5 * (spread[a] + spread[b]));
      worst = std::max(worst, ratio);
      std::printf("  %-12s %-12s mean difference %.5f   ratio %.3f\n", poses[a].c_str(), poses[b].c_str(), diff, ratio);
    }
  std::printf("largest ratio %.3f (a ratio well below 1: the component is stable under pose changes)\n", worst);
  return 0;
}
