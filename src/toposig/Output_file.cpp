// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Output_file.h"
#include "Command_line.h"

#include <cstdio>
#include <unistd.h>

namespace toposig {

Output_file::Output_file(const std::string& path) : m_path(path == "-" ? "" : path)
{
  if (m_path.empty()) return;
  m_temporary = m_path + ".part" + std::to_string(static_cast<long>(getpid()));
  m_file.open(m_temporary, std::ios::binary);
  if (!m_file) throw Usage_error("cannot write " + m_path + ": cannot create a file in its folder");
}

Output_file::~Output_file()
{
  if (!m_path.empty() && !m_committed) {
    m_file.close();
    std::remove(m_temporary.c_str());
  }
}

void Output_file::commit()
{
  if (m_path.empty()) {
    std::cout.flush();
    if (!std::cout) throw Usage_error("cannot write to standard output");
    return;
  }
  m_file.close();
  if (!m_file) throw Usage_error("cannot write " + m_path + ": write error (disk full?)");
  if (std::rename(m_temporary.c_str(), m_path.c_str()) != 0)
    throw Usage_error("cannot write " + m_path + ": cannot rename the temporary file into place");
  m_committed = true;
}

} // namespace toposig
