// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_PROGRESS_H
#define TOPOSIG_PROGRESS_H

#include <chrono>
#include <cstddef>
#include <string>

namespace toposig {

/// Seconds elapsed since `start`, for the timings the commands report.
double seconds_since(std::chrono::steady_clock::time_point start);

/// Progress of a computation over base vertices, on standard error (never on
/// standard output, which may carry the results).  On a terminal: one bar
/// rewritten with '\r'; otherwise a plain line every 10 % or 5 s.
class Progress
{
  std::string m_label;
  std::size_t m_total, m_done = 0;
  bool m_enabled, m_terminal;
  std::chrono::steady_clock::time_point m_start, m_last_line;
  std::size_t m_next_tenth = 1;

  void print();

public:
  /// `label` names the command, e.g. "toposig signatures"; nothing is printed
  /// when `enabled` is false.
  Progress(const std::string& label, std::size_t total, bool enabled);
  bool enabled() const { return m_enabled; }
  /// `done` vertices of the total are done.
  void update(std::size_t done);
  /// Ends the bar's line on a terminal (once; the destructor does it too, so
  /// that an error message after a failed run starts on a line of its own).
  void finish();
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
};

} // namespace toposig

#endif // TOPOSIG_PROGRESS_H
