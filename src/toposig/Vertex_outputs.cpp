// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Vertex_outputs.h"

#include "Array_io.h"
#include "Diagram_io.h"
#include "Text_input.h"

#include <cstdio>
#include <filesystem>

namespace toposig {

namespace TS = CGAL::Topological_signatures_3;

std::string signature_format(const std::string& format_option, const std::string& output)
{
  if (!format_option.empty()) return format_option;
  return has_extension(output, ".npy") ? "npy" : has_extension(output, ".ply") ? "ply" : "csv";
}

void check_signature_output(const std::string& format, bool color_by_given, long long color_by, long long dim,
                            const std::string& output)
{
  const bool to_stdout = output.empty() || output == "-";
  if (format != "csv" && to_stdout)
    throw Usage_error("--format " + format + " is binary and needs -o FILE (only csv goes to standard output)");
  if (color_by_given && format != "ply") throw Usage_error("--color-by applies to --format ply only");
  if (color_by >= dim)
    throw Usage_error("--color-by " + std::to_string(color_by) + " is out of range: the signatures have " +
                      std::to_string(dim) + " components, 0 to " + std::to_string(dim - 1));
}

void write_signatures(const Base_vertex_job& job, const std::vector<std::vector<double> >& signatures,
                      const std::string& format, std::size_t dim, std::size_t color_by, Output_file& output)
{
  const bool to_stdout = job.output.empty() || job.output == "-";
  if (format == "npy") {
    std::vector<const std::vector<double>*> rows;
    for (Mesh::Vertex_index v : job.base_vertices) rows.push_back(&signatures[v]);
    write_npy(output.stream(), rows, dim);
    if (job.chosen_vertices) {
      job.write_vertex_ids();
    } else { // rows are then all the vertices: a list left by an earlier run would mislead
      std::error_code ignored;
      std::filesystem::remove(job.output + ".vertices.txt", ignored);
    }
    output.commit();
    return;
  }
  if (format == "ply") {
    write_ply(output.stream(), job.mesh, signatures, dim, color_by);
    if (job.sampled) job.write_vertex_ids();
    output.commit();
    return;
  }
  std::ostream& out = output.stream();
  out << "vertex";
  for (std::size_t k = 0; k < dim; ++k) out << ",s" << k;
  out << '\n';
  for (Mesh::Vertex_index v : job.base_vertices) {
    out << static_cast<std::size_t>(v);
    for (double x : signatures[v]) {
      out << ',';
      out << format_number(x);
    }
    out << '\n';
  }
  if (job.sampled && !to_stdout) job.write_vertex_ids();
  output.commit();
}

std::vector<double> row_of_diagram(const TS::Persistence_diagram& d)
{
  std::vector<double> row;
  for (const TS::Persistence_point& p : d) {
    row.push_back(p.birth);
    row.push_back(p.death);
  }
  return row;
}

TS::Persistence_diagram diagram_of_row(const std::vector<double>& row)
{
  TS::Persistence_diagram d;
  for (std::size_t i = 0; i + 1 < row.size(); i += 2) {
    TS::Persistence_point p;
    p.birth = row[i];
    p.death = row[i + 1];
    d.push_back(p);
  }
  return d;
}

void write_diagrams(const Base_vertex_job& job, const std::vector<TS::Persistence_diagram>& diagrams, bool npy,
                    const std::string& npy_prefix, Output_file* output)
{
  // One NPY per base vertex on request: float64, shape (points, 2), inf as the
  // death of the essential point. A file that cannot be written removes those
  // written before it, so that a failed run leaves no partial set.
  if (npy) {
    std::vector<std::string> written;
    try {
      for (Mesh::Vertex_index v : job.base_vertices) {
        std::vector<std::vector<double> > points;
        for (const TS::Persistence_point& p : diagrams[v]) points.push_back({p.birth, p.death});
        std::vector<const std::vector<double>*> rows;
        for (const auto& point : points) rows.push_back(&point);
        const std::string path = npy_prefix + std::to_string(static_cast<std::size_t>(v)) + ".npy";
        Output_file file(path);
        write_npy(file.stream(), rows, 2);
        file.commit();
        written.push_back(path);
      }
    } catch (...) {
      for (const std::string& path : written) std::remove(path.c_str());
      throw;
    }
  }
  if (output == nullptr) return;
  std::ostream& out = output->stream();
  for (Mesh::Vertex_index v : job.base_vertices)
    for (const TS::Persistence_point& p : diagrams[v]) {
      out << static_cast<std::size_t>(v) << ' ';
      out << format_number(p.birth);
      out << ' ';
      out << format_number(p.death);
      out << '\n';
    }
  if (job.sampled && !job.output.empty() && job.output != "-") job.write_vertex_ids();
  output->commit();
}

} // namespace toposig
