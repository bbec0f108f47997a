// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_OUTPUT_FILE_H
#define TOPOSIG_OUTPUT_FILE_H

#include <fstream>
#include <iostream>
#include <string>

namespace toposig {

/// Standard output, or a file written under a temporary name and renamed into
/// place by `commit()`: an interrupted run never leaves a half-written result.
/// A symbolic link is followed (the file it names is replaced, the link kept); a
/// path that exists and is not a regular file (a device such as /dev/null, a
/// FIFO) is written in place, since renaming over it would replace it;
/// /dev/stdout, /dev/fd/1 and /proc/self/fd/1 are standard output.
class Output_file
{
  std::string m_path, m_temporary; // m_temporary empty: written in place
  std::string m_target;             // the file that the temporary replaces
  std::ofstream m_file;
  bool m_committed = false;
  int m_slot = -1; // where the interrupt handler finds the temporary path

public:
  explicit Output_file(const std::string& path); // "" or "-": standard output
  ~Output_file();
  std::ostream& stream() { return m_path.empty() ? std::cout : m_file; }
  void commit();
};

/// Makes SIGINT and SIGTERM remove the temporary files of the `Output_file`s
/// being written and exit with status 130.
void install_interrupt_handler();

/// Whether a progress bar's line is open on the terminal: the interrupt
/// handler then ends it before its message.
void set_progress_line_open(bool open);

} // namespace toposig

#endif // TOPOSIG_OUTPUT_FILE_H
