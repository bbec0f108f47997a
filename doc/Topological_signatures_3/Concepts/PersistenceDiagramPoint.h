/*!
\ingroup PkgTopologicalSignatures3Concepts
\cgalConcept

The concept `PersistenceDiagramPoint` describes the value type of the ranges taken
by `signature_vector()`, `bottleneck_distance()` and `bottleneck_matching()`: a
point of a persistence diagram, with a birth and a death
read as `double`, in the convention of the package (`birth <= death`; the death is
`+infinity` for an essential point).

The set of models is closed: these functions read the two coordinates through
internal overloads (`internal::birth_of()`, `internal::death_of()`) for the two
models below (and classes derived from `Persistence_point`).

| model | birth | death |
|---|---|---|
| `CGAL::Topological_signatures_3::Persistence_point` | `p.birth` | `p.death` |
| `std::pair<T, T>`, `T` convertible to `double` | `p.first` | `p.second` |

Requirements on the values, checked by these functions, which throw
`std::invalid_argument` otherwise:
- neither coordinate is NaN;
- the birth is not `+infinity`;
- `birth <= death` (no point below the diagonal);
- `signature_vector()` with log scaling (the default): both coordinates are
  greater than `-1`.

The saddle and peak of a `Persistence_point` are not read.

\cgalHasModel `CGAL::Topological_signatures_3::Persistence_point`
\cgalHasModel `std::pair<T, T>`

\sa `signature_vector()`
\sa `bottleneck_distance()`
*/
class PersistenceDiagramPoint
{
public:
  /// \name Access (for exposition: the actual accessors are those of the table)
  /// @{

  /// The birth, `f(s)` for a point of the package's diagrams.
  double birth() const;

  /// The death, `f(p)` for a point of the package's diagrams, `+infinity` for an
  /// essential point.
  double death() const;

  /// @}
};
