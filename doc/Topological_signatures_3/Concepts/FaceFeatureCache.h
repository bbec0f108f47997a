/*!
\ingroup PkgTopologicalSignatures3Concepts
\cgalConcept

The concept `FaceFeatureCache` describes where `compute_face_features()` looks
up and keeps the costly parts of the features of one mesh (the classical
descriptors, the heat kernel signature, the global and local vertex
signatures), so that a second run over the same mesh computes none of them.
Each part is a row-major matrix of doubles named by a key that holds the
version of its definition (see `No_face_feature_cache` for the keys): a cache
that serves an entry of its key and shape serves features computed as this
version computes them.  It is passed by `std::ref`, and called from the
calling thread only.

\cgalHasModel `CGAL::Topological_signatures_3::No_face_feature_cache` (keeps nothing);
the command-line tool keeps NPY files in a folder, keyed by the mesh file.

\sa `compute_face_features()`
*/
class FaceFeatureCache
{
public:
  /// \name Operations
  /// @{

  /// Fills `values` (`rows` x `columns`, row-major) and returns `true` when the
  /// cache holds an entry of `key` of that shape whose values can be used (all
  /// finite); returns `false` otherwise, and the part is computed.
  bool find(const std::string& key, std::size_t rows, std::size_t columns, std::vector<double>& values);

  /// Keeps the part just computed.
  void store(const std::string& key, std::size_t rows, std::size_t columns, const std::vector<double>& values);

  /// @}
};
