// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Progress.h"

#include <algorithm>
#include "Output_file.h"

#include <cstdio>
#include <unistd.h>

namespace toposig {

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

namespace {

std::string duration(double seconds)
{
  char buffer[32];
  if (seconds < 10)
    std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  else if (seconds < 60)
    std::snprintf(buffer, sizeof buffer, "%.0f s", seconds);
  else if (seconds < 3600)
    std::snprintf(buffer, sizeof buffer, "%d min %02d s", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%d h %02d min", static_cast<int>(seconds) / 3600,
                  static_cast<int>(seconds) / 60 % 60);
  return buffer;
}

} // namespace

Progress::Progress(const std::string& label, std::size_t total, bool enabled)
    : m_label(label), m_total(total), m_enabled(enabled && total > 0), m_terminal(isatty(2) == 1),
      m_start(std::chrono::steady_clock::now()), m_last_line(m_start)
{
  if (m_enabled && m_terminal) {
    print();
    set_progress_line_open(true);
  }
}

void Progress::update(std::size_t done)
{
  if (!m_enabled) return;
  m_done = std::min(done, m_total); // a caller's count past the total would underflow the bar
  const auto now = std::chrono::steady_clock::now();
  if (m_terminal) { // redrawn at most ten times a second, and at the end
    if (m_done == m_total || now - m_last_line >= std::chrono::milliseconds(100)) {
      m_last_line = now;
      print();
    }
    return;
  }
  // Plain lines (a log file, a pipe): at each tenth crossed, or every 5 s.
  bool due = false;
  while (m_next_tenth <= 10 && m_done * 10 >= m_next_tenth * m_total) {
    ++m_next_tenth;
    due = true;
  }
  if (due || now - m_last_line >= std::chrono::seconds(5)) {
    m_last_line = now;
    print();
  }
}

void Progress::print()
{
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double rate = elapsed > 0 ? m_done / elapsed : 0;
  const int percent = static_cast<int>(100.0 * m_done / m_total);
  std::string line = m_label + ": " + std::to_string(m_done) + "/" + std::to_string(m_total) + " vertices (" +
                     std::to_string(percent) + " %)";
  if (m_done > 0) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0f", rate);
    line += ", " + std::string(buffer) + " vertices/s";
    line += m_done < m_total ? ", " + duration((m_total - m_done) / rate) + " left" : ", done in " + duration(elapsed);
  }
  if (m_terminal) {
    const std::size_t width = 24, filled = width * m_done / m_total;
    // "\033[K" clears what a longer previous line left on the right.
    std::fprintf(stderr, "\r[%s%s] %s\033[K", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), line.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish()
{
  if (!m_enabled || !m_terminal) return;
  m_enabled = false;
  std::fputc('\n', stderr);
  set_progress_line_open(false);
}

} // namespace toposig
