// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// `toposig._toposig`: the package on NumPy arrays.  The pure-Python layer
// (`toposig/__init__.py`) accepts a `Mesh` or the two arrays `V, F` wherever a
// mesh is asked for, and holds the scikit-learn transformer.

#include "Distance_backend_names.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Polygon_soup_mesh.h"
#include "Text_input.h"

#include <CGAL/Topological_signatures_3.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_features.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>
#include <CGAL/Topological_signatures_3/Shape_matching/match_shapes.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace TS = CGAL::Topological_signatures_3;
using toposig::Mesh;

namespace {

typedef boost::graph_traits<Mesh>::vertex_descriptor Vertex;
typedef py::array_t<double, py::array::c_style | py::array::forcecast> Double_array;
typedef py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> Index_array;

/// A checked triangle mesh and the distance backend its functions use.
struct Py_mesh
{
  Mesh mesh;
  std::string distance;
};

const std::vector<std::string> distance_names{"dijkstra", "exact", "heat"};

std::string checked_distance(const std::string& name)
{
  for (const std::string& d : distance_names)
    if (name == d) return name;
  throw std::invalid_argument("distance must be \"dijkstra\", \"exact\" or \"heat\", not \"" + name + "\"");
}

/// Vertex indices from any array of integers, or of floats that are whole numbers.
Index_array index_array(const py::object& object, const char* name)
{
  const py::array a = py::array::ensure(object);
  if (!a) throw std::invalid_argument(std::string(name) + " must be an array of vertex indices");
  const char kind = a.dtype().kind();
  if (kind == 'f') {
    const py::array_t<double, py::array::forcecast> values(a);
    for (py::ssize_t i = 0; i < values.size(); ++i) {
      const double x = values.data()[i];
      if (!std::isfinite(x) || x != std::floor(x))
        throw std::invalid_argument(std::string(name) + " must hold whole vertex indices, not " + std::to_string(x));
    }
  } else if (kind != 'i' && kind != 'u' && a.size() > 0) {
    throw std::invalid_argument(std::string(name) + " must hold vertex indices (integers)");
  }
  return Index_array::ensure(a);
}

Py_mesh make_mesh(const Double_array& V, const py::object& F_any, const std::string& distance)
{
  const Index_array F = index_array(F_any, "F");
  if (V.ndim() != 2 || V.shape(1) != 3)
    throw std::invalid_argument("V must be an array of shape (n, 3), not of " + std::to_string(V.ndim()) +
                                " dimensions" + (V.ndim() == 2 ? " and shape (" + std::to_string(V.shape(0)) + ", " +
                                                                     std::to_string(V.shape(1)) + ")"
                                                               : std::string()));
  if (F.ndim() != 2 || F.shape(1) != 3)
    throw std::invalid_argument("F must be an array of shape (m, 3) of vertex indices (triangles)");
  std::vector<toposig::Kernel::Point_3> points;
  auto v = V.unchecked<2>();
  for (py::ssize_t i = 0; i < V.shape(0); ++i) points.emplace_back(v(i, 0), v(i, 1), v(i, 2));
  std::vector<std::vector<std::size_t> > faces;
  auto f = F.unchecked<2>();
  for (py::ssize_t i = 0; i < F.shape(0); ++i) {
    std::vector<std::size_t> face;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t index = f(i, k);
      if (index < 0 || index >= V.shape(0))
        throw std::invalid_argument("F[" + std::to_string(i) + ", " + std::to_string(k) + "] = " + std::to_string(index) +
                                    " is not a vertex index (V has " + std::to_string(V.shape(0)) + " rows)");
      face.push_back(static_cast<std::size_t>(index));
    }
    faces.push_back(face);
  }
  Py_mesh m{toposig::polygon_soup_mesh(std::move(points), std::move(faces), "Mesh(V, F)", "Mesh(V, F)", {}), checked_distance(distance)};
  toposig::require_vertices_and_edges(m.mesh, "Mesh(V, F)");
  return m;
}

/// The vertices of `vertices` (one index, or a 1-dimensional array of them), every vertex if none.
std::vector<Vertex> vertex_list(const Py_mesh& m, const std::optional<py::object>& vertices, const char* name)
{
  std::vector<Vertex> list;
  const std::int64_t n = static_cast<std::int64_t>(m.mesh.number_of_vertices());
  if (!vertices) {
    for (Vertex v : m.mesh.vertices()) list.push_back(v);
    return list;
  }
  const Index_array a = index_array(*vertices, name);
  if (a.ndim() > 1) throw std::invalid_argument(std::string(name) + " must be a 1-dimensional array of vertex indices");
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    const std::int64_t v = a.data()[i];
    if (v < 0 || v >= n)
      throw std::invalid_argument("vertex " + std::to_string(v) + " is out of range: the mesh has " +
                                  std::to_string(n) + " vertices");
    list.push_back(Vertex(static_cast<Mesh::size_type>(v)));
  }
  return list;
}

/// Runs `f(callback)` without the GIL; the callback, told of each group of base
/// vertices, asks to stop on Ctrl-C, which then raises KeyboardInterrupt.
template <typename F>
void interruptible(F&& f)
{
  std::atomic<bool> interrupted(false);
  auto callback = [&](std::size_t, std::size_t) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      return false;
    }
    return true;
  };
  {
    py::gil_scoped_release release;
    f(callback);
  }
  if (interrupted) throw py::error_already_set();
}

py::array_t<double> diagram_array(const TS::Persistence_diagram& d)
{
  py::array_t<double> out({static_cast<py::ssize_t>(d.size()), py::ssize_t(2)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < d.size(); ++i) {
    o(i, 0) = d[i].birth;
    o(i, 1) = d[i].death;
  }
  return out;
}

std::vector<std::pair<double, double> > diagram_points(const Double_array& a, const char* name)
{
  std::vector<std::pair<double, double> > points;
  if (a.size() == 0) return points;
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument(std::string(name) + " must be an array of shape (p, 2) of (birth, death) pairs");
  auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) points.emplace_back(v(i, 0), v(i, 1));
  return points;
}

template <typename NamedParameters>
auto signature_parameters(std::size_t dim, bool log, bool ecc, std::optional<double> ball_radius,
                          const NamedParameters& np)
{
  if (dim < 1) throw std::invalid_argument("dim must be at least 1");
  return np.signature_dimension(dim)
      .use_log_scaling(log)
      .add_eccentricity_term(ecc)
      .ball_radius(ball_radius ? *ball_radius : std::numeric_limits<double>::infinity());
}

py::array_t<double> signatures(const Py_mesh& m, const std::optional<py::object>& vertices, std::size_t dim,
                               bool log, bool ecc, std::optional<double> ball_radius, int threads)
{
  if (threads < 0) throw std::invalid_argument("threads must be 0 (all cores) or more");
  const std::vector<Vertex> base = vertex_list(m, vertices, "vertices");
  std::vector<std::vector<double> > rows(m.mesh.number_of_vertices());
  auto map = boost::make_iterator_property_map(rows.begin(), get(boost::vertex_index, m.mesh));
  interruptible([&](auto callback) {
    toposig::with_distance_backend(m.distance, [&](auto backend) {
      const auto np = signature_parameters(dim, log, ecc, ball_radius, TS::parameters::distance_backend(backend));
      TS::compute_vertex_signatures<CGAL::Parallel_if_available_tag>(
          m.mesh, map,
          np.base_vertices(std::cref(base)).number_of_threads(std::size_t(threads)).progress_callback(callback));
    });
  });
  py::array_t<double> out({static_cast<py::ssize_t>(base.size()), static_cast<py::ssize_t>(dim)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < base.size(); ++i)
    for (std::size_t j = 0; j < dim; ++j) o(i, j) = rows[base[i]][j];
  return out;
}

py::list persistence_diagrams(const Py_mesh& m, const std::optional<py::object>& vertices, int threads)
{
  if (threads < 0) throw std::invalid_argument("threads must be 0 (all cores) or more");
  const std::vector<Vertex> base = vertex_list(m, vertices, "vertices");
  std::vector<TS::Persistence_diagram> diagrams(m.mesh.number_of_vertices());
  auto map = boost::make_iterator_property_map(diagrams.begin(), get(boost::vertex_index, m.mesh));
  interruptible([&](auto callback) {
    toposig::with_distance_backend(m.distance, [&](auto backend) {
      TS::compute_vertex_persistence_diagrams<CGAL::Parallel_if_available_tag>(
          m.mesh, map,
          TS::parameters::distance_backend(backend)
              .base_vertices(std::cref(base))
              .number_of_threads(std::size_t(threads))
              .progress_callback(callback));
    });
  });
  py::list out;
  for (Vertex v : base) out.append(diagram_array(diagrams[v]));
  return out;
}

py::object persistence_diagram(const Py_mesh& m, const py::object& vertex, bool return_vertices)
{
  if (index_array(vertex, "vertex").ndim() != 0) throw std::invalid_argument("vertex must be one vertex index");
  const std::vector<Vertex> base = vertex_list(m, vertex, "vertex");
  TS::Persistence_diagram d;
  {
    py::gil_scoped_release release;
    toposig::with_distance_backend(m.distance, [&](auto backend) {
      d = TS::vertex_persistence_diagram(m.mesh, base[0], TS::parameters::distance_backend(backend));
    });
  }
  if (!return_vertices) return diagram_array(d);
  py::array_t<std::int64_t> saddles(static_cast<py::ssize_t>(d.size())), peaks(static_cast<py::ssize_t>(d.size()));
  auto s = saddles.mutable_unchecked<1>();
  auto p = peaks.mutable_unchecked<1>();
  for (std::size_t i = 0; i < d.size(); ++i) {
    s(i) = d[i].saddle == TS::Persistence_point::no_vertex ? -1 : static_cast<std::int64_t>(d[i].saddle);
    p(i) = static_cast<std::int64_t>(d[i].peak);
  }
  return py::make_tuple(diagram_array(d), saddles, peaks);
}

py::array_t<double> geodesic_distances(const Py_mesh& m, const py::object& sources)
{
  const bool one = index_array(sources, "sources").ndim() == 0;
  const std::vector<Vertex> list = vertex_list(m, sources, "sources");
  const std::size_t n = m.mesh.number_of_vertices();
  py::array_t<double> out(one ? std::vector<py::ssize_t>{static_cast<py::ssize_t>(n)}
                              : std::vector<py::ssize_t>{static_cast<py::ssize_t>(list.size()), static_cast<py::ssize_t>(n)});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    toposig::with_distance_backend(m.distance, [&](auto backend) {
      const auto np = TS::parameters::distance_backend(backend);
      TS::Base_vertex_persistence<Mesh, std::decay_t<decltype(np)> > pipeline(m.mesh, np);
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::vector<double>& d = pipeline.distances(list[k]);
        std::copy(d.begin(), d.end(), o + k * n);
      }
    });
  }
  return out;
}

py::array_t<double> signature_vector(const Double_array& diagram, std::size_t dim, bool log, bool ecc)
{
  const auto points = diagram_points(diagram, "diagram");
  py::array_t<double> out(static_cast<py::ssize_t>(dim));
  std::vector<double> values;
  TS::signature_vector(points, std::back_inserter(values),
                       signature_parameters(dim, log, ecc, std::nullopt, TS::parameters::default_values()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

double bottleneck_distance(const Double_array& a, const Double_array& b)
{
  const auto pa = diagram_points(a, "a"), pb = diagram_points(b, "b");
  py::gil_scoped_release release;
  return TS::bottleneck_distance(pa, pb);
}

py::tuple bottleneck_matching(const Double_array& a, const Double_array& b)
{
  const auto pa = diagram_points(a, "a"), pb = diagram_points(b, "b");
  TS::Bottleneck_matching m;
  {
    py::gil_scoped_release release;
    m = TS::bottleneck_matching(pa, pb);
  }
  py::array_t<std::int64_t> pairs({static_cast<py::ssize_t>(m.pairs.size()), py::ssize_t(2)});
  auto o = pairs.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.pairs.size(); ++i) {
    o(i, 0) = m.pairs[i].first == TS::Bottleneck_matching::no_point ? -1 : static_cast<std::int64_t>(m.pairs[i].first);
    o(i, 1) = m.pairs[i].second == TS::Bottleneck_matching::no_point ? -1 : static_cast<std::int64_t>(m.pairs[i].second);
  }
  return py::make_tuple(m.distance, pairs);
}

py::tuple read_mesh(const std::string& path)
{
  const Mesh mesh = toposig::read_mesh(path);
  py::array_t<double> V({static_cast<py::ssize_t>(mesh.number_of_vertices()), py::ssize_t(3)});
  auto v = V.mutable_unchecked<2>();
  for (Vertex x : mesh.vertices())
    for (int c = 0; c < 3; ++c) v(x.idx(), c) = mesh.point(x)[c];
  py::array_t<std::int64_t> F({static_cast<py::ssize_t>(mesh.number_of_faces()), py::ssize_t(3)});
  auto f = F.mutable_unchecked<2>();
  for (auto face : mesh.faces()) {
    int k = 0;
    for (Vertex x : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      if (k == 3) throw std::invalid_argument(path + ": face " + std::to_string(face.idx()) +
                                              " is not a triangle: read_mesh returns triangle meshes");
      f(face.idx(), k++) = static_cast<std::int64_t>(x.idx());
    }
  }
  return py::make_tuple(V, F);
}

py::dict quality_dict(const TS::Map_quality& q)
{
  py::dict d;
  d["distortion"] = q.distortion;
  d["coverage"] = q.coverage;
  d["orthogonality"] = q.orthogonality;
  d["commutativity"] = q.commutativity;
  return d;
}

// The map of the chosen candidate; with `return_quality`, also its quality and the candidates'.
py::object match(const Py_mesh& source, const Py_mesh& target, bool use_signature, int basis_size,
                 int functional_map_size, bool zoomout, bool compare_candidates, bool return_quality,
                 int candidate_basis_size)
{
  TS::Matching_result result;
  {
    py::gil_scoped_release release;
    const auto np = TS::parameters::use_signature(use_signature)
                        .basis_size(basis_size)
                        .functional_map_size(functional_map_size)
                        .use_zoomout(zoomout)
                        .compare_candidates(compare_candidates)
                        .candidate_basis_size(candidate_basis_size);
    const TS::Matching_shape s = TS::prepare_matching_shape<CGAL::Parallel_if_available_tag>(source.mesh, np);
    const TS::Matching_shape t = TS::prepare_matching_shape<CGAL::Parallel_if_available_tag>(target.mesh, np);
    result = TS::match_prepared_shapes<CGAL::Parallel_if_available_tag>(s, t, np);
  }
  const TS::Point_to_point_map& map = result.final_map();
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(map.size()));
  for (std::size_t i = 0; i < map.size(); ++i) out.mutable_data()[i] = static_cast<std::int64_t>(map[i]);
  if (!return_quality) return std::move(out);
  py::dict quality = quality_dict(result.quality);
  quality["chosen"] = result.candidates[result.chosen].name;
  py::list candidates;
  for (const TS::Matching_candidate& c : result.candidates) {
    py::dict d = quality_dict(c.quality);
    d["name"] = c.name;
    candidates.append(d);
  }
  quality["candidates"] = candidates;
  return py::make_tuple(out, quality);
}

/// A trained face labeler: the model of `train_face_labeling_model()`.
struct Py_labeler
{
  TS::Face_labeling_model model;
};

typedef boost::graph_traits<Mesh>::face_descriptor Face;

std::vector<std::vector<double> > face_features(const Mesh& mesh, const TS::Face_feature_options& options)
{
  std::vector<std::vector<double> > rows(mesh.number_of_faces());
  TS::compute_face_features<CGAL::Parallel_if_available_tag>(
      mesh, boost::make_iterator_property_map(rows.begin(), get(boost::face_index, mesh)), options);
  return rows;
}

Py_labeler train_labeler(const std::vector<Py_mesh*>& meshes, const std::vector<py::object>& labels,
                         const std::string& classifier, bool use_signature, bool use_hks,
                         std::optional<double> smoothness, int trees)
{
  if (meshes.size() != labels.size())
    throw std::invalid_argument("train_labeler needs one label array per mesh (" + std::to_string(meshes.size()) +
                                " meshes, " + std::to_string(labels.size()) + " label arrays)");
  if (meshes.empty()) throw std::invalid_argument("train_labeler needs at least one mesh");
  TS::Face_classifier kind;
  if (classifier == "forest") kind = TS::Face_classifier::random_forest;
  else if (classifier == "xgboost") kind = TS::Face_classifier::boosted_trees;
  else if (classifier == "knn") kind = TS::Face_classifier::nearest_neighbours;
  else throw std::invalid_argument("classifier must be \"forest\", \"xgboost\" or \"knn\", not \"" + classifier + "\"");
  TS::Face_feature_options options;
  options.with_signature = use_signature;
  options.with_hks = use_hks;
  std::vector<std::vector<int> > label_values;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const Index_array a = index_array(labels[k], "labels");
    if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != meshes[k]->mesh.number_of_faces())
      throw std::invalid_argument("labels[" + std::to_string(k) + "] must hold one label per face (" +
                                  std::to_string(meshes[k]->mesh.number_of_faces()) + " faces)");
    std::vector<int> values;
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      if (a.data()[i] < 0 || a.data()[i] > 1023)
        throw std::invalid_argument("labels[" + std::to_string(k) + "] holds " + std::to_string(a.data()[i]) +
                                    ": labels go from 0 to 1023");
      values.push_back(static_cast<int>(a.data()[i]));
    }
    label_values.push_back(std::move(values));
  }
  Py_labeler labeler;
  {
    py::gil_scoped_release release;
    TS::Face_labeling_training_set set(options);
    for (std::size_t k = 0; k < meshes.size(); ++k) {
      const Mesh& mesh = meshes[k]->mesh;
      std::vector<std::vector<double> > rows = face_features(mesh, options);
      set.add_shape(mesh, boost::make_iterator_property_map(rows.begin(), get(boost::face_index, mesh)),
                    boost::make_iterator_property_map(label_values[k].begin(), get(boost::face_index, mesh)));
    }
    const auto np = TS::parameters::face_classifier(kind).number_of_trees(trees);
    labeler.model = smoothness ? TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(set, np.smoothness(*smoothness))
                               : TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(set, np);
  }
  return labeler;
}

py::array_t<std::int64_t> label(const Py_labeler& labeler, const Py_mesh& m)
{
  std::vector<int> found(m.mesh.number_of_faces());
  {
    py::gil_scoped_release release;
    std::vector<std::vector<double> > rows = face_features(m.mesh, labeler.model.features);
    TS::label_faces<CGAL::Parallel_if_available_tag>(
        labeler.model, m.mesh, boost::make_iterator_property_map(rows.begin(), get(boost::face_index, m.mesh)),
        boost::make_iterator_property_map(found.begin(), get(boost::face_index, m.mesh)));
  }
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(found.size()));
  std::copy(found.begin(), found.end(), out.mutable_data());
  return out;
}

void save_labeler(const Py_labeler& labeler, const std::string& path) { toposig::write_model(path, labeler.model); }

Py_labeler load_labeler(const std::string& path) { return Py_labeler{toposig::read_model(path)}; }

} // namespace

PYBIND11_MODULE(_toposig, m)
{
  m.doc() = "Stable topological signatures for points on 3D shapes (the C++ core of the toposig package).";
  // The tool's error kinds: a file that cannot be opened or written is an OSError, bad input a ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const toposig::Usage_error& e) {
      const std::string what = e.what();
      if (what.rfind("cannot open", 0) == 0 || what.rfind("cannot write", 0) == 0 ||
          what.find("is a directory") != std::string::npos)
        PyErr_SetString(PyExc_OSError, e.what());
      else
        PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<Py_mesh>(m, "Mesh")
      .def(py::init(&make_mesh), py::arg("V"), py::arg("F"), py::arg("distance") = "dijkstra")
      .def_property_readonly("distance", [](const Py_mesh& x) { return x.distance; })
      .def_property_readonly("number_of_vertices", [](const Py_mesh& x) { return x.mesh.number_of_vertices(); })
      .def_property_readonly("number_of_faces", [](const Py_mesh& x) { return x.mesh.number_of_faces(); });
  m.def("read_mesh", &read_mesh, py::arg("path"));
  m.def("signatures", &signatures, py::arg("mesh"), py::arg("vertices") = py::none(), py::arg("dim") = 10,
        py::arg("log") = true, py::arg("ecc") = false, py::arg("ball_radius") = py::none(), py::arg("threads") = 0);
  m.def("persistence_diagrams", &persistence_diagrams, py::arg("mesh"), py::arg("vertices") = py::none(),
        py::arg("threads") = 0);
  m.def("persistence_diagram", &persistence_diagram, py::arg("mesh"), py::arg("vertex"),
        py::arg("return_vertices") = false);
  m.def("geodesic_distances", &geodesic_distances, py::arg("mesh"), py::arg("sources"));
  m.def("signature_vector", &signature_vector, py::arg("diagram"), py::arg("dim") = 10, py::arg("log") = true,
        py::arg("ecc") = false);
  m.def("bottleneck_distance", &bottleneck_distance, py::arg("a"), py::arg("b"));
  m.def("bottleneck_matching", &bottleneck_matching, py::arg("a"), py::arg("b"));
  m.def("match", &match, py::arg("source"), py::arg("target"), py::arg("use_signature") = true,
        py::arg("basis_size") = 120, py::arg("functional_map_size") = 30, py::arg("zoomout") = true,
        py::arg("compare_candidates") = true, py::arg("return_quality") = false, py::arg("candidate_basis_size") = 0);
  py::class_<Py_labeler>(m, "Labeler")
      .def("label", &label, py::arg("mesh"))
      .def("save", &save_labeler, py::arg("path"))
      .def_static("load", &load_labeler, py::arg("path"))
      .def_property_readonly("label_count", [](const Py_labeler& l) { return l.model.label_count; })
      .def_property_readonly("feature_names", [](const Py_labeler& l) { return l.model.feature_names; });
  m.def("train_labeler", &train_labeler, py::arg("meshes"), py::arg("labels"), py::arg("classifier") = "forest",
        py::arg("use_signature") = true, py::arg("use_hks") = true, py::arg("smoothness") = py::none(),
        py::arg("trees") = 100);
}
