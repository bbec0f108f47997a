// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_VIEW_ASSETS_H
#define TOPOSIG_VIEW_ASSETS_H

// The files of the page of `toposig view`, compiled into the tool (see
// embed_assets.cmake): "page" (the HTML template), "style", "view" (its
// script), and, when the build found them, "three" and "orbit_controls"
// (three.js and its OrbitControls).

#include <map>
#include <string>

namespace toposig {

const std::map<std::string, std::string>& view_assets();

} // namespace toposig

#endif // TOPOSIG_VIEW_ASSETS_H
