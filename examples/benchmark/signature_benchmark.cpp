// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// Benchmark of the all-vertex signature pipeline against its lower bound, in one
// run on the same machine:
//   (a) Boost.Graph Dijkstra from every base vertex alone, one thread, edge
//       lengths precomputed: the cost of the distances with the stock tools;
//   (b) the full pipeline (distances, diagram, vector) with 1 and with all threads,
//       its time per stage, and its peak resident memory (in a child process).
// Prints ratios against (a).  Usage:
//   signature_benchmark [--sources K] [--threads N] MESH [MESH ...]
// A mesh written `loop:PATH` is Loop-subdivided once (about four times the vertices).
// `--sources K` times K evenly spaced base vertices instead of all of them.

#include <CGAL/Topological_signatures_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace TS = CGAL::Topological_signatures_3;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Mesh load(const std::string& spec)
{
  const bool loop = spec.rfind("loop:", 0) == 0;
  const std::string path = loop ? spec.substr(5) : spec;
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "cannot read " << path << "\n";
    std::exit(1);
  }
  if (loop) CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
  return mesh;
}

std::vector<Vertex> sources_of(const Mesh& mesh, std::size_t count)
{
  std::vector<Vertex> s;
  const std::size_t n = mesh.number_of_vertices();
  if (count == 0 || count >= n) count = n;
  for (std::size_t k = 0; k < count; ++k) s.push_back(Vertex(static_cast<Mesh::size_type>(k * n / count)));
  return s;
}

// (a) Stock Boost.Graph Dijkstra on the Surface_mesh, lengths precomputed once.
double boost_dijkstra_all(const Mesh& mesh, const std::vector<Vertex>& sources)
{
  auto length = get(CGAL::dynamic_edge_property_t<double>(), mesh);
  for (auto e : mesh.edges())
    put(length, e, std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh)))));
  std::vector<double> d(mesh.number_of_vertices());
  auto dmap = boost::make_iterator_property_map(d.begin(), get(boost::vertex_index, mesh));
  double checksum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (Vertex s : sources) {
    boost::dijkstra_shortest_paths(mesh, s, boost::weight_map(length).distance_map(dmap));
    checksum += d[0];
  }
  const double t = seconds_since(start);
  if (checksum < 0) std::cout << checksum; // keep the work
  return t;
}

template <typename NP>
double pipeline_all(const Mesh& mesh, const NP& np)
{
  std::vector<std::vector<double> > sig(mesh.number_of_vertices());
  auto map = boost::make_iterator_property_map(sig.begin(), get(boost::vertex_index, mesh));
  const auto start = std::chrono::steady_clock::now();
  TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(mesh, map, np);
  return seconds_since(start);
}

// Stage times on one thread, base vertices in the pipeline's groups (as
// compute_vertex_signatures() runs them): distances alone, then distances +
// diagram; the vector is the rest of the full pipeline.
void stage_times(const Mesh& mesh, const std::vector<Vertex>& sources, double& distances, double& diagrams)
{
  auto np = TS::parameters::base_vertices(sources);
  typedef TS::internal::Base_vertex_pipeline<Mesh, decltype(np)> Pipeline;
  double checksum = 0;
  auto start = std::chrono::steady_clock::now();
  TS::internal::for_each_base_vertex<CGAL::Sequential_tag>(mesh, np, [&](Pipeline& pipeline, std::size_t, Vertex s) {
    checksum += pipeline.distances(pipeline.index_of(s))[0];
  });
  distances = seconds_since(start);
  start = std::chrono::steady_clock::now();
  TS::internal::for_each_base_vertex<CGAL::Sequential_tag>(mesh, np, [&](Pipeline& pipeline, std::size_t, Vertex s) {
    checksum += static_cast<double>(pipeline.diagram(pipeline.index_of(s)).size());
  });
  diagrams = seconds_since(start);
  if (checksum < 0) std::cout << checksum;
}

// The child process: signatures of the sources with all threads, then its own peak RSS.
int memory_probe(const std::string& spec, std::size_t count, std::size_t threads)
{
  Mesh mesh = load(spec);
  auto sources = sources_of(mesh, count);
  pipeline_all(mesh, TS::parameters::base_vertices(sources).number_of_threads(threads));
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%ld\n", usage.ru_maxrss); // kilobytes
  return 0;
}

double peak_memory_mb(const char* self, const std::string& spec, std::size_t count, std::size_t threads)
{
  const std::string command = std::string("'") + self + "' --memory-probe --sources " + std::to_string(count) +
                              " --threads " + std::to_string(threads) + " '" + spec + "'";
  FILE* pipe = popen(command.c_str(), "r");
  long kb = -1;
  if (pipe) {
    if (std::fscanf(pipe, "%ld", &kb) != 1) kb = -1;
    pclose(pipe);
  }
  return kb / 1024.0;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t count = 0, threads = 0;
  bool probe = false;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sources" && i + 1 < argc) count = std::stoul(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::stoul(argv[++i]);
    else if (a == "--memory-probe") probe = true;
    else meshes.push_back(a);
  }
  if (meshes.empty()) {
    std::cerr << "usage: signature_benchmark [--sources K] [--threads N] MESH [MESH ...]\n";
    return 2;
  }
  if (probe) return memory_probe(meshes[0], count, threads);

  const unsigned cores = threads ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
  std::printf("# all-vertex signatures (D = 10, log scaling), Dijkstra distances; %u threads at most\n", cores);
  std::printf("# (a) = Boost.Graph Dijkstra from each base vertex, 1 thread; times in seconds\n");
  std::printf("%-22s %7s %7s %9s %9s %9s %8s %8s %8s %7s %7s %8s\n", "mesh", "n", "bases", "(a)", "1 thread",
              "all thr.", "dist.", "persist.", "vector", "1t/(a)", "all/(a)", "peak MB");
  for (const std::string& spec : meshes) {
    Mesh mesh = load(spec);
    const auto sources = sources_of(mesh, count);
    const double a = boost_dijkstra_all(mesh, sources);
    const double one = pipeline_all(mesh, TS::parameters::base_vertices(sources).number_of_threads(1));
    const double all = pipeline_all(mesh, TS::parameters::base_vertices(sources).number_of_threads(threads));
    double dist = 0, diag = 0;
    stage_times(mesh, sources, dist, diag);
    const double peak = peak_memory_mb(argv[0], spec, count, threads);
    std::string name = spec.substr(spec.find_last_of('/') + 1);
    if (spec.rfind("loop:", 0) == 0) name = "loop(" + name + ")";
    std::printf("%-22s %7zu %7zu %9.3f %9.3f %9.3f %8.3f %8.3f %8.3f %7.3f %7.3f %8.1f\n", name.c_str(),
                static_cast<std::size_t>(mesh.number_of_vertices()), sources.size(), a, one, all, dist, diag - dist,
                std::max(0.0, one - diag), one / a, all / a, peak);
    std::fflush(stdout);
  }
  return 0;
}
