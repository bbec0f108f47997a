// Named parameters of the Topological_signatures_3 package, as an X-macro list
// (no include guard on purpose: parameters.h includes it several times).
// CGAL_add_named_parameter(tag type, tag value, function name)
CGAL_add_named_parameter(edge_weight_t, edge_weight, edge_weight_map)
CGAL_add_named_parameter(distance_backend_t, distance_backend, distance_backend)
CGAL_add_named_parameter(signature_dimension_t, signature_dimension, signature_dimension)
CGAL_add_named_parameter(use_log_scaling_t, use_log_scaling, use_log_scaling)
CGAL_add_named_parameter(eccentricity_term_t, eccentricity_term, add_eccentricity_term)
CGAL_add_named_parameter(base_vertices_t, base_vertices, base_vertices)
CGAL_add_named_parameter(number_of_threads_t, number_of_threads, number_of_threads)
CGAL_add_named_parameter(ball_radius_t, ball_radius, ball_radius)
