// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_MODEL_CHECK_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_MODEL_CHECK_H

// XGBoost (1.7) trusts the model it loads: a string length beyond the end of
// the bytes makes its UBJSON reader copy out of bounds, a child index out of
// range or a cycle in a tree makes its predictor read out of bounds or loop
// for ever, a leaf value NaN gives NaN probabilities.  Model files of versions
// 1 and 2 have no checksum to keep such bytes from it, so every XGBoost
// payload is read here first, as the UBJSON specification (draft 12) reads
// it, and its trees are checked as the predictor walks them.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_signatures_3 {
namespace internal {
namespace xgboost_check {

struct Problem
{
  std::string what;
};

[[noreturn]] inline void refuse(const std::string& what) { throw Problem{what}; }

inline std::string number_text(double x)
{
  if (x == std::floor(x) && std::fabs(x) < 1e18) return std::to_string(static_cast<long long>(x));
  return std::to_string(x);
}

// A UBJSON value.  The items of an array that are numbers go to `numbers`
// (XGBoost's node arrays hold thousands of them), the others to `items`.
struct Value
{
  enum Kind { null, boolean, number, string, array, object } kind = null;
  double x = 0;
  std::string text;
  std::vector<double> numbers;
  std::vector<Value> items;
  std::vector<std::pair<std::string, Value> > members;

  const Value* member(const char* key) const
  {
    if (kind != object) return nullptr;
    for (const auto& m : members)
      if (m.first == key) return &m.second;
    return nullptr;
  }
};

constexpr int ubjson_max_depth = 64;

class Ubjson_reader
{
public:
  explicit Ubjson_reader(const std::string& bytes) : b_(bytes) {}

  Value document()
  {
    Value v = value(next_byte("a value"), 0);
    if (at_ != b_.size()) fail("bytes after the end of the document");
    return v;
  }

private:
  const std::string& b_;
  std::size_t at_ = 0;
  std::size_t values_ = 0; // kept, other than numbers

  [[noreturn]] void fail(const std::string& what) const
  {
    refuse("is not well-formed UBJSON: " + what + " at byte " + std::to_string(at_));
  }

  std::size_t left() const { return b_.size() - at_; }

  static std::string printable(char c)
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 32 && u < 127) return std::string(1, c);
    static const char hex[] = "0123456789abcdef";
    return std::string("\\x") + hex[u >> 4] + hex[u & 15];
  }

  char next_byte(const char* expected)
  {
    if (at_ >= b_.size()) fail(std::string("the bytes end where ") + expected + " is expected");
    return b_[at_++];
  }

  // `size` bytes, big-endian, as an unsigned integer.
  std::uint64_t big_endian(int size, const char* what)
  {
    if (static_cast<std::size_t>(size) > left()) fail(std::string("the bytes end inside ") + what);
    std::uint64_t x = 0;
    for (int i = 0; i < size; ++i) x = (x << 8) | static_cast<unsigned char>(b_[at_ + i]);
    at_ += size;
    return x;
  }

  // Two's complement of `size` bytes: the sign bit extended, then the 8 bytes
  // read as signed (no arithmetic that could overflow on -2^63).
  static long long as_signed(std::uint64_t x, int size)
  {
    if (size < 8 && (x >> (8 * size - 1)) & 1) x |= ~std::uint64_t(0) << (8 * size);
    long long r;
    std::memcpy(&r, &x, 8);
    return r;
  }

  static int integer_size(char marker)
  {
    switch (marker) {
    case 'i': case 'U': return 1;
    case 'I': return 2;
    case 'l': return 4;
    case 'L': return 8;
    default: return 0;
    }
  }

  // A length or count: an integer, not negative and at most the bytes left
  // (every item or character takes at least one byte, so more is corrupt, and
  // would make a reader allocate or loop that many times).
  std::size_t size(const char* what)
  {
    const std::string a_what = std::string("a ") + what;
    const char marker = next_byte(a_what.c_str());
    const int bytes = integer_size(marker);
    if (bytes == 0) {
      --at_;
      fail(a_what + " that is not an integer (marker '" + printable(marker) + "')");
    }
    const std::uint64_t raw = big_endian(bytes, a_what.c_str());
    const long long n = marker == 'U' ? static_cast<long long>(raw) : as_signed(raw, bytes);
    if (n < 0) fail(std::string("a negative ") + what + " (" + std::to_string(n) + ")");
    if (static_cast<unsigned long long>(n) > left())
      fail(a_what + " of " + std::to_string(n) + " with " + std::to_string(left()) + " bytes left");
    return static_cast<std::size_t>(n);
  }

  Value value(char marker, int depth)
  {
    Value v;
    switch (marker) {
    case 'Z': return v;
    case 'T': case 'F': v.kind = Value::boolean; v.x = marker == 'T'; return v;
    case 'i': case 'U': case 'I': case 'l': case 'L': {
      const int bytes = integer_size(marker);
      const std::uint64_t raw = big_endian(bytes, "a number");
      v.kind = Value::number;
      v.x = marker == 'U' ? static_cast<double>(raw) : static_cast<double>(as_signed(raw, bytes));
      return v;
    }
    case 'd': {
      const std::uint32_t raw = static_cast<std::uint32_t>(big_endian(4, "a number"));
      float f;
      std::memcpy(&f, &raw, 4);
      v.kind = Value::number;
      v.x = f;
      return v;
    }
    case 'D': {
      const std::uint64_t raw = big_endian(8, "a number");
      std::memcpy(&v.x, &raw, 8);
      v.kind = Value::number;
      return v;
    }
    case 'S': {
      const std::size_t n = size("string length");
      v.kind = Value::string;
      v.text = b_.substr(at_, n);
      at_ += n;
      return v;
    }
    case '[': case '{': container(v, marker == '{', depth + 1); return v;
    case 'C': case 'H':
      // XGBoost reads neither: 'C' as a signed char where UBJSON says unsigned,
      // so that a value checked here could be another one there.
      --at_;
      fail("a marker XGBoost does not read ('" + printable(marker) + "')");
    default: --at_; fail("an unknown marker '" + printable(marker) + "'");
    }
  }

  void container(Value& v, bool object, int depth)
  {
    if (depth > ubjson_max_depth) fail("containers nested more than " + std::to_string(ubjson_max_depth) + " deep");
    v.kind = object ? Value::object : Value::array;
    char type = 0;
    if (at_ < b_.size() && b_[at_] == '$') {
      ++at_;
      type = next_byte("the type of a typed container");
      // Typed containers of numbers only, as XGBoost writes them: no typed
      // object, nor items of no bytes (a count of them costs time, not bytes).
      if (object || type == '\0' || !std::strchr("iUIlLdD", type)) {
        --at_;
        fail("a typed " + std::string(object ? "object" : "array") + " of type '" + printable(type) +
             "' (XGBoost writes typed arrays of numbers only)");
      }
      if (at_ >= b_.size() || b_[at_] != '#') fail("a typed container without its count");
    }
    bool counted = false;
    std::size_t count = 0;
    if (at_ < b_.size() && b_[at_] == '#') {
      ++at_;
      counted = true;
      count = size("container count");
    }
    const char close = object ? '}' : ']';
    for (std::size_t i = 0; !counted || i < count; ++i) {
      if (!counted) {
        const char* expected = object ? "a key or '}'" : "a value or ']'";
        char c = next_byte(expected);
        while (c == 'N') c = next_byte(expected); // no-op
        if (c == close) return;
        --at_;
      }
      std::string key;
      if (object) {
        const std::size_t n = size("key length");
        key = b_.substr(at_, n);
        at_ += n;
      }
      Value item = value(type ? type : next_byte("a value"), depth);
      // Memory: a Value takes some 100 bytes, and can come of 1 or 2 bytes read
      // ('Z', "[]"); XGBoost's models have about one per 100 bytes.
      if (item.kind != Value::number && ++values_ > b_.size() / 16 + 1024)
        fail("more values than bytes / 16 (no XGBoost model has as many)");
      if (object)
        v.members.emplace_back(std::move(key), std::move(item));
      else if (item.kind == Value::number)
        v.numbers.push_back(item.x);
      else
        v.items.push_back(std::move(item));
    }
  }
};

// The checks of the model, as XGBoost's predictor reads it.

[[noreturn]] inline void unusable(const std::string& what) { refuse("is not a model XGBoost can use: " + what); }

inline const Value& need(const Value& v, const char* key, const std::string& where)
{
  const Value* m = v.member(key);
  if (m == nullptr) unusable("no \"" + std::string(key) + "\" in " + where);
  return *m;
}

// XGBoost writes its parameters as strings ("43"), a few as numbers.
inline double number_of(const Value& v, const std::string& what)
{
  if (v.kind == Value::number) return v.x;
  if (v.kind == Value::string && !v.text.empty()) {
    char* end = nullptr;
    const double x = std::strtod(v.text.c_str(), &end);
    if (end == v.text.c_str() + v.text.size()) return x;
  }
  unusable(what + " is not a number");
}

// Whether x is a whole number from low to high (false for NaN).
inline bool whole_in(double x, double low, double high) { return x >= low && x <= high && x == std::floor(x); }

inline long long whole_number_of(const Value& v, const std::string& what, double low, double high)
{
  const double x = number_of(v, what);
  if (!whole_in(x, low, high))
    unusable(what + " is " + number_text(x) + ", not a whole number from " +
           number_text(low) + " to " + number_text(high));
  return static_cast<long long>(x);
}

inline const std::vector<double>& node_values(const Value& tree, const char* key, const std::string& where, std::size_t nodes)
{
  const Value& v = need(tree, key, where);
  if (v.kind != Value::array || !v.items.empty())
    unusable(where + ": " + key + " is not an array of numbers");
  if (v.numbers.size() != nodes)
    unusable(where + ": " + key + " has " + std::to_string(v.numbers.size()) +
           " values for " + std::to_string(nodes) + " nodes");
  return v.numbers;
}

inline void check_tree(const Value& tree, const std::string& where, long long features)
{
  if (tree.kind != Value::object) unusable(where + " is not an object");
  const std::size_t nodes = static_cast<std::size_t>(
      whole_number_of(need(need(tree, "tree_param", where), "num_nodes", where + "'s tree_param"), where + " num_nodes",
                      1, 1 << 30));
  const auto& left = node_values(tree, "left_children", where, nodes);
  const auto& right = node_values(tree, "right_children", where, nodes);
  const auto& parent = node_values(tree, "parents", where, nodes);
  const auto& feature = node_values(tree, "split_indices", where, nodes);
  const auto& threshold = node_values(tree, "split_conditions", where, nodes); // the leaf value at a leaf
  const auto& split_type = node_values(tree, "split_type", where, nodes);
  for (const char* key : {"default_left", "base_weights"}) node_values(tree, key, where, nodes);
  auto bad = [&](std::size_t node, const std::string& what) {
    unusable(where + ", node " + std::to_string(node) + ": " + what);
  };
  // XGBoost reads the categories of every node whose split type is not 0,
  // indexing its arrays with values of the model: this package trains none.
  for (std::size_t node = 0; node < nodes; ++node)
    if (split_type[node] != 0) bad(node, "a categorical split (this package trains numerical ones)");
  for (const char* key : {"categories", "categories_nodes", "categories_segments", "categories_sizes"})
    if (const Value* v = tree.member(key))
      if (v->kind != Value::array || !v->numbers.empty() || !v->items.empty())
        unusable(where + ": " + key + " is not empty (this package trains no categorical split)");
  // From the root, every node reached once, and from its parent: no child out
  // of range, no cycle, no node left out (XGBoost follows the parent of every
  // node as it loads, the children as it predicts).
  std::vector<char> reached(nodes, 0);
  std::vector<std::size_t> stack{0};
  std::size_t count = 0;
  while (!stack.empty()) {
    const std::size_t node = stack.back();
    stack.pop_back();
    if (reached[node]) bad(node, "reached twice (its nodes are not a tree)");
    reached[node] = 1;
    ++count;
    if (!std::isfinite(threshold[node])) bad(node, left[node] == -1 ? "a non-finite leaf value" : "a non-finite threshold");
    if (left[node] == -1 && right[node] == -1) continue;
    for (double child : {left[node], right[node]}) {
      if (!whole_in(child, 1, static_cast<double>(nodes) - 1))
        bad(node, "a child index of " + number_text(child) + " for " + std::to_string(nodes) + " nodes");
      if (parent[static_cast<std::size_t>(child)] != static_cast<double>(node))
        bad(static_cast<std::size_t>(child), "its parent is " + number_text(parent[static_cast<std::size_t>(child)]) +
                                                 ", not the node " + std::to_string(node) + " whose child it is");
    }
    if (!whole_in(feature[node], 0, static_cast<double>(features) - 1))
      bad(node, "a split on feature " + number_text(feature[node]) + " of " + std::to_string(features));
    stack.push_back(static_cast<std::size_t>(left[node]));
    stack.push_back(static_cast<std::size_t>(right[node]));
  }
  if (count != nodes)
    unusable(where + ": " + std::to_string(nodes - count) +
           " of its nodes are not reached from the root");
}

inline void check_model(const Value& root, std::size_t feature_count, std::size_t label_count)
{
  const Value& learner = need(root, "learner", "the document");
  const Value& parameters = need(learner, "learner_model_param", "learner");
  // A count of the payload that must be the one the model file's header gives.
  auto file_count = [](const Value& v, const std::string& name, std::size_t expected, const char* unit) {
    const double n = static_cast<double>(expected);
    return whole_number_of(v, name + " (the model file has " + std::to_string(expected) + " " + unit + ")", n, n);
  };
  const long long features =
      file_count(need(parameters, "num_feature", "learner_model_param"), "num_feature", feature_count, "features");
  const long long classes =
      file_count(need(parameters, "num_class", "learner_model_param"), "num_class", label_count, "labels");
  if (!std::isfinite(number_of(need(parameters, "base_score", "learner_model_param"), "base_score")))
    unusable("a non-finite base_score");
  // The objective gives the meaning of the outputs: softmax over the labels.
  const Value& objective = need(learner, "objective", "learner");
  const Value& objective_name = need(objective, "name", "objective");
  if (objective_name.kind != Value::string || objective_name.text != "multi:softprob")
    unusable("an objective other than multi:softprob (the one this package trains)");
  file_count(need(need(objective, "softmax_multiclass_param", "objective"), "num_class", "softmax_multiclass_param"),
             "the objective's num_class", label_count, "labels");
  const Value& booster = need(learner, "gradient_booster", "learner");
  const Value& name = need(booster, "name", "gradient_booster");
  if (name.kind != Value::string || name.text != "gbtree")
    unusable("a booster other than gbtree (the only one this package trains)");
  const Value& model = need(booster, "model", "gradient_booster");
  const Value& trees = need(model, "trees", "the gbtree model");
  if (trees.kind != Value::array || !trees.numbers.empty())
    unusable("trees is not an array of trees");
  const double count = static_cast<double>(trees.items.size());
  const Value& tree_counts = need(model, "gbtree_model_param", "the gbtree model");
  whole_number_of(need(tree_counts, "num_trees", "gbtree_model_param"), "num_trees (" + number_text(count) + " trees)",
                  count, count);
  // Boosting gives 1 tree per label and round, a forest (--classifier forest)
  // num_parallel_tree: whole layers of them.
  const long long parallel =
      whole_number_of(need(tree_counts, "num_parallel_tree", "gbtree_model_param"), "num_parallel_tree", 1,
                      std::max<double>(1, count));
  const long long groups_per_layer = std::max<long long>(1, classes);
  if (parallel > 1 && static_cast<long long>(count) % (parallel * groups_per_layer) != 0)
    unusable(number_text(count) + " trees are not whole layers of num_parallel_tree (" + std::to_string(parallel) +
             ") trees for each of " + std::to_string(groups_per_layer) + " labels");
  const Value& groups = need(model, "tree_info", "the gbtree model");
  if (groups.kind != Value::array || !groups.items.empty() || groups.numbers.size() != trees.items.size())
    unusable("tree_info does not give one output group per tree");
  // XGBoost puts each tree at the place its "id" says: every place must be filled.
  std::vector<char> placed(trees.items.size(), 0);
  for (std::size_t t = 0; t < trees.items.size(); ++t) {
    const std::string where = "tree " + std::to_string(t);
    const std::size_t id =
        static_cast<std::size_t>(whole_number_of(need(trees.items[t], "id", where), "the id of " + where, 0, count - 1));
    if (placed[id]) unusable("two trees have the id " + std::to_string(id));
    placed[id] = 1;
    const double group = groups.numbers[t];
    if (!whole_in(group, 0, std::max<double>(1, classes) - 1))
      unusable(where + " has the output group " + number_text(group) + " of " + std::to_string(classes));
    check_tree(trees.items[t], where, features);
  }
}

} // namespace xgboost_check

// Returns an empty string when `bytes` is one well-formed UBJSON document,
// of the markers XGBoost reads (every length and count within the bytes
// left, typed arrays of numbers only, containers closed, nesting at most 64
// deep, nothing after it), holding a gbtree model of objective
// multi:softprob whose `num_feature` and `num_class` are those of the model
// file (`feature_count`, `label_count`, which `label` checks against what it
// computes), whose tree ids fill their places and `tree_info` output groups
// are below `num_class`, and whose trees XGBoost can load and walk: per tree,
// arrays of `num_nodes` values, every node reached once from the root and
// from the parent it names, children in range, split features below
// `num_feature`, numerical splits only, finite values.  Otherwise returns
// what is wrong: "is not well-formed UBJSON: ... at byte N" or "is not a
// model XGBoost can use: ...".
inline std::string xgboost_model_problem(const std::string& bytes, std::size_t feature_count, std::size_t label_count)
{
  try {
    xgboost_check::check_model(xgboost_check::Ubjson_reader(bytes).document(), feature_count, label_count);
  } catch (const xgboost_check::Problem& p) {
    return p.what;
  }
  return "";
}

} // namespace internal
} // namespace Topological_signatures_3
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_SEGMENTATION_INTERNAL_XGBOOST_MODEL_CHECK_H
