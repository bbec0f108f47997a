// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The classifier of face labeling against CGAL's: XGBoost's random forest (the
// package's) and CGAL's ETHZ random forest (CGAL::Classification), trained on
// the same faces of the same features, their probabilities smoothed by the
// same CRF, scored on the Princeton benchmark's test meshes.
//
// Usage: forest_comparison WORK [TREES DEPTH [ETHZ_TREES ETHZ_DEPTH]]
// WORK: the folder of examples/benchmark/psb_table1.py (the unpacked benchmark
// in WORK/psb, the features cached in WORK/cache by a run of it: the features
// are then read, not computed).  Prints per category the mean Rand index error
// (%) of each classifier without the CRF and with CRF weights 0.05 and 0.1, and
// the training times; then the means.

#include "Face_feature_files.h"
#include "Label_files.h"
#include "Mesh_io.h"
#include "Progress.h"

#include <CGAL/Classification/ETHZ/Random_forest_classifier.h>
#include <CGAL/Classification/Feature_base.h>
#include <CGAL/Classification/Feature_set.h>
#include <CGAL/Classification/Label_set.h>
#include <CGAL/Topological_signatures_3/Segmentation/face_labeling.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_signatures_3;
namespace fs = std::filesystem;
using toposig::Mesh;
using toposig::seconds_since;

namespace {

// One column of a row-major matrix of floats, as a CGAL::Classification feature.
class Column : public CGAL::Classification::Feature_base
{
  const std::vector<float>& m_rows;
  std::size_t m_columns, m_column;

public:
  Column(const std::vector<float>& rows, std::size_t columns, std::size_t column)
      : m_rows(rows), m_columns(columns), m_column(column)
  {
    set_name("column_" + std::to_string(column));
  }
  float value(std::size_t item) override { return m_rows[item * m_columns + m_column]; }
};

struct Shape
{
  Mesh mesh;
  std::vector<double> rows; // faces x features
  std::vector<std::size_t> labels;
  std::vector<std::vector<std::size_t> > segmentations;
  TS::Face_adjacency adjacency;
};

// Mean Rand index error (%) over the test shapes of the CRF labels of each weight.
std::vector<double> errors(const std::vector<Shape>& test, const std::vector<std::vector<double> >& probabilities,
                           std::size_t label_count, const std::vector<double>& weights)
{
  std::vector<double> result(weights.size(), 0.);
  for (std::size_t s = 0; s < test.size(); ++s)
    for (std::size_t w = 0; w < weights.size(); ++w) {
      const std::vector<std::size_t> labels =
          TS::crf_face_labeling(probabilities[s], label_count, test[s].adjacency, weights[w]);
      const std::vector<std::size_t> segments = TS::label_connected_components(labels, test[s].adjacency.edges);
      result[w] += 100 * TS::mean_rand_index_error(segments, test[s].segmentations) / double(test.size());
    }
  return result;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "usage: forest_comparison WORK [TREES DEPTH [ETHZ_TREES ETHZ_DEPTH]]\n";
    return 2;
  }
  const fs::path work = argv[1];
  const int trees = argc > 3 ? std::stoi(argv[2]) : 100, depth = argc > 3 ? std::stoi(argv[3]) : 12;
  const int ethz_trees = argc > 5 ? std::stoi(argv[4]) : trees, ethz_depth = argc > 5 ? std::stoi(argv[5]) : depth;
  const std::vector<double> weights{0, 0.05, 0.1};
  toposig::Feature_run run;
  run.cache_dir = (work / "cache").string();
  run.quiet = true;
  const std::vector<std::string> names = TS::face_feature_names(run.options);

  std::ifstream categories((work / "psb" / "categories.tsv").string());
  std::string line;
  std::getline(categories, line);
  std::vector<double> sum_xgb(weights.size(), 0.), sum_ethz(weights.size(), 0.);
  double time_xgb = 0, time_ethz = 0;
  int count = 0;
  std::printf("%-10s %27s %27s %8s %8s\n", "category", "XGBoost forest (0/.05/.1)", "ETHZ forest (0/.05/.1)",
              "t_xgb", "t_ethz");
  while (std::getline(categories, line)) {
    std::istringstream fields(line);
    std::string category, id_list;
    std::getline(fields, category, '\t');
    std::getline(fields, id_list, '\t');
    std::vector<int> ids;
    std::istringstream id_stream(id_list);
    for (std::string id; std::getline(id_stream, id, ',');) ids.push_back(std::stoi(id));
    std::sort(ids.begin(), ids.end());
    std::vector<Shape> train, test;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const fs::path folder = work / "psb" / category;
      const std::string mesh_path = (folder / (std::to_string(ids[k]) + ".off")).string();
      Shape s;
      s.mesh = toposig::read_mesh(mesh_path);
      const std::vector<std::vector<double> > rows = toposig::face_features_of(s.mesh, mesh_path, run);
      for (const std::vector<double>& row : rows) s.rows.insert(s.rows.end(), row.begin(), row.end());
      s.labels = toposig::read_face_labels((folder / (std::to_string(ids[k]) + ".lab")).string(),
                                           s.mesh.number_of_faces());
      for (const fs::directory_entry& e : fs::directory_iterator(folder / "seg"))
        if (e.path().filename().string().rfind(std::to_string(ids[k]) + "_", 0) == 0)
          s.segmentations.push_back(toposig::read_face_segments(e.path().string(), s.mesh.number_of_faces()));
      s.adjacency = TS::face_adjacency(s.mesh);
      (k < 5 ? train : test).push_back(std::move(s));
    }
    const std::size_t columns = names.size();

    // XGBoost's forest, as `toposig train` trains it.
    auto start = std::chrono::steady_clock::now();
    TS::Face_labeling_training_set set(run.options);
    for (Shape& s : train) {
      std::vector<std::vector<double> > rows(s.labels.size());
      for (std::size_t f = 0; f < rows.size(); ++f)
        rows[f].assign(s.rows.begin() + f * columns, s.rows.begin() + (f + 1) * columns);
      const auto face_index = get(boost::face_index, s.mesh);
      set.add_shape(s.mesh, boost::make_iterator_property_map(rows.begin(), face_index),
                    boost::make_iterator_property_map(s.labels.begin(), face_index));
    }
    const TS::Face_labeling_model model =
        TS::train_face_labeling_model<CGAL::Parallel_if_available_tag>(set, TS::parameters::number_of_trees(trees)
                                                                                 .smoothness(0.));
    const double t_xgb = seconds_since(start);
    std::vector<std::vector<double> > p_xgb;
    for (const Shape& s : test)
      p_xgb.push_back(TS::internal::xgboost_predict(model.payload, TS::internal::float_rows(s.rows, columns), columns,
                                                    model.label_count, 0));

    // CGAL's ETHZ forest on the same faces (those train_face_labeling_model()
    // draws), the test faces in the same feature set with no ground truth.
    start = std::chrono::steady_clock::now();
    std::vector<float> items;
    std::vector<int> truth;
    for (std::size_t i = 0; i < train.size(); ++i)
      for (std::size_t f : TS::internal::sample_faces(train[i].labels.size(), 6000, 1000 + i)) {
        for (std::size_t c = 0; c < columns; ++c) items.push_back(static_cast<float>(train[i].rows[f * columns + c]));
        truth.push_back(static_cast<int>(train[i].labels[f]));
      }
    const std::size_t first_test = truth.size();
    for (const Shape& s : test) {
      for (double x : s.rows) items.push_back(static_cast<float>(x));
      truth.insert(truth.end(), s.labels.size(), -1);
    }
    CGAL::Classification::Label_set labels;
    for (std::size_t l = 0; l < model.label_count; ++l) labels.add(("label_" + std::to_string(l)).c_str());
    CGAL::Classification::Feature_set features;
    for (std::size_t c = 0; c < columns; ++c) features.add<Column>(items, columns, c);
    CGAL::Classification::ETHZ::Random_forest_classifier forest(labels, features);
    forest.train<CGAL::Parallel_if_available_tag>(truth, true, static_cast<std::size_t>(ethz_trees),
                                                  static_cast<std::size_t>(ethz_depth));
    const double t_ethz = seconds_since(start);
    std::vector<std::vector<double> > p_ethz;
    std::size_t item = first_test;
    std::vector<float> out;
    for (const Shape& s : test) {
      std::vector<double> p;
      for (std::size_t f = 0; f < s.labels.size(); ++f, ++item) {
        forest(item, out);
        // ETHZ's outputs are votes, not normalized: as probabilities for the CRF.
        double total = 0;
        for (float x : out) total += x;
        for (float x : out) p.push_back(total > 0 ? x / total : 1. / double(out.size()));
      }
      p_ethz.push_back(std::move(p));
    }
    const std::vector<double> e_xgb = errors(test, p_xgb, model.label_count, weights),
                              e_ethz = errors(test, p_ethz, model.label_count, weights);
    std::printf("%-10s %8.2f %8.2f %8.2f  %8.2f %8.2f %8.2f %8.1f %8.1f\n", category.c_str(), e_xgb[0], e_xgb[1],
                e_xgb[2], e_ethz[0], e_ethz[1], e_ethz[2], t_xgb, t_ethz);
    std::fflush(stdout);
    for (std::size_t w = 0; w < weights.size(); ++w) {
      sum_xgb[w] += e_xgb[w];
      sum_ethz[w] += e_ethz[w];
    }
    time_xgb += t_xgb;
    time_ethz += t_ethz;
    ++count;
  }
  std::printf("%-10s %8.2f %8.2f %8.2f  %8.2f %8.2f %8.2f %8.1f %8.1f\n", "mean", sum_xgb[0] / count,
              sum_xgb[1] / count, sum_xgb[2] / count, sum_ethz[0] / count, sum_ethz[1] / count, sum_ethz[2] / count,
              time_xgb / count, time_ethz / count);
  std::printf("trees %d depth %d (ETHZ: %d, %d); time ratio ETHZ / XGBoost %.2f\n", trees, depth, ethz_trees,
              ethz_depth, time_ethz / time_xgb);
  return 0;
}
