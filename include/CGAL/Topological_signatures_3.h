// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_TOPOLOGICAL_SIGNATURES_3_H
#define CGAL_TOPOLOGICAL_SIGNATURES_3_H

/// \file Topological_signatures_3.h
/// The whole package: stable topological signatures for points on 3D shapes
/// (Carriere, Oudot, Ovsjanikov, SGP 2015).

#include <CGAL/Topological_signatures_3/Base_vertex_persistence.h>
#include <CGAL/Topological_signatures_3/Persistence_diagram.h>
#include <CGAL/Topological_signatures_3/bottleneck_distance.h>
#include <CGAL/Topological_signatures_3/compute_vertex_signatures.h>
#include <CGAL/Topological_signatures_3/distance_backends.h>
#include <CGAL/Topological_signatures_3/geodesic_distances.h>
#include <CGAL/Topological_signatures_3/parameters.h>
#include <CGAL/Topological_signatures_3/signature_vector.h>
#include <CGAL/Topological_signatures_3/superlevel_persistence.h>
#include <CGAL/Topological_signatures_3/vertex_persistence_diagram.h>

#endif // CGAL_TOPOLOGICAL_SIGNATURES_3_H
