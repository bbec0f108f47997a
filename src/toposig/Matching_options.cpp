// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Matching_options.h"
#include "Progress.h"
#include "Text_input.h"

#include <chrono>
#include <iostream>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

void Matching_options::add_to(CLI::App* app, bool estimation)
{
  CLI::Option* without = app->add_flag("--without-signature", without_signature, "HKS and WKS only");
  add_integer(app, "--basis-size", basis_size, 3, 1000, "Laplace-Beltrami eigenpairs per shape")->type_name("K");
  fmap_size_option = add_integer(app, "--fmap-size", functional_map_size, 2, 1000,
                                 "size of the estimated functional map, at most --basis-size (default 30, or "
                                 "--basis-size if smaller)")
                         ->type_name("K");
  fmap_size_option->default_str("");
  add_non_negative(app, "--alpha", commutativity_weight,
                   "weight of the commutativity with the Laplacians, on eigenvalues divided by lambda_K of SOURCE")
      ->type_name("A");
  if (estimation) {
    add_non_negative(app, "--beta", descriptor_commutativity_weight,
                     "weight of the descriptor-commutativity term (every 2nd probe's multiplication operator)")
        ->type_name("B");
    signature_weight_option =
        add_non_negative(app, "--signature-weight", signature_weight, "weight of each signature probe")
            ->type_name("W")
            ->excludes(without);
  }
  add_integer(app, "--signature-dim", signature_dimension, 1, 1000, "components of the signature")
      ->type_name("D")
      ->excludes(without);
  add_value(app, "--cache", cache,
            "keep each shape's basis and descriptors in DIR and reuse them when the mesh file and parameters are "
            "the same")
      ->type_name("DIR");
  app->add_flag("--quiet", quiet, "no timings");
}

void Matching_options::check()
{
  // Without --fmap-size, the default is cut to a smaller basis.
  if (fmap_size_option->count() == 0) functional_map_size = std::min(functional_map_size, basis_size);
  if (functional_map_size > basis_size)
    throw Usage_error("--fmap-size must be between 2 and " + std::to_string(basis_size) + " (--basis-size), not \"" +
                      std::to_string(functional_map_size) + "\"");
}

Mesh read_matching_mesh(const std::string& path, const Matching_options& o)
{
  Mesh mesh = read_triangle_mesh(path);
  if (mesh.number_of_vertices() <= static_cast<std::size_t>(o.basis_size))
    throw Usage_error("--basis-size " + std::to_string(o.basis_size) + " needs meshes of more vertices (" +
                      std::to_string(mesh.number_of_vertices()) + ")");
  return mesh;
}

TS::Matching_shape shape_of(const std::string& path, const Mesh& mesh, const Matching_options& o, bool use_signature,
                            const char* role)
{
  Matching_options p = o;
  if (!use_signature) p.without_signature = true;
  const std::string& cache_dir = o.cache;
  const bool quiet = o.quiet;
  const auto start = std::chrono::steady_clock::now();
  const Shape_cache cache(cache_dir, path);
  const std::string key = matching_cache_key(static_cast<int>(p.basis_size), p.hks_times, p.wks_energies,
                                             static_cast<int>(p.signature_dimension));
  TS::Matching_shape shape;
  if (load_matching_shape(cache, key, shape, p.use_signature(), mesh.number_of_vertices())) {
    if (!quiet) std::cout << role << ": " << mesh.number_of_vertices() << " vertices, from the cache in "
                          << seconds_since(start) << " s\n";
    return shape;
  }
  shape = TS::prepare_matching_shape<Matching_concurrency_tag>(mesh, named_parameters(p));
  store_matching_shape(cache, key, shape);
  if (!quiet) std::cout << role << ": " << mesh.number_of_vertices() << " vertices, basis and descriptors"
                        << (p.use_signature() ? " and signatures" : "") << " in " << seconds_since(start) << " s\n";
  return shape;
}

std::string probe_layout(const Matching_options& o)
{
  const std::array<std::size_t, 3> n = TS::probe_function_counts(named_parameters(o));
  return "hks " + std::to_string(n[0]) + " wks " + std::to_string(n[1]) + " signature " + std::to_string(n[2]);
}

std::size_t probe_count(const Matching_options& o)
{
  const std::array<std::size_t, 3> n = TS::probe_function_counts(named_parameters(o));
  return n[0] + n[1] + n[2];
}

} // namespace toposig
