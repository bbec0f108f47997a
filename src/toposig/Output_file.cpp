// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Output_file.h"
#include "Command_line.h"

#include <csignal>
#include <cstdio>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace toposig {

namespace {

// The temporary paths, where a signal handler can read them: fixed buffers (no
// allocation in the handler), each published by its flag once written; several
// slots, since `signatures -o FILE.npy` writes the array and the vertex ids at once.
const int slots = 4;
char temporary_paths[slots][4096];
volatile std::sig_atomic_t slot_used[slots] = {};
volatile std::sig_atomic_t progress_line_open = 0;

int register_temporary(const std::string& path)
{
  if (path.size() >= sizeof temporary_paths[0]) return -1; // not removed on a signal; still removed on errors
  for (int i = 0; i < slots; ++i)
    if (!slot_used[i]) {
      std::memcpy(temporary_paths[i], path.c_str(), path.size() + 1);
      slot_used[i] = 1;
      return i;
    }
  return -1;
}

void unregister_temporary(int slot)
{
  if (slot >= 0) slot_used[slot] = 0;
}

extern "C" void on_interrupt(int)
{
  // Only async-signal-safe calls here: unlink, write, _exit.
  for (int i = 0; i < slots; ++i)
    if (slot_used[i]) unlink(temporary_paths[i]);
  static const char message[] = "\ntoposig: interrupted\n";
  const int skip = progress_line_open ? 0 : 1;
  ssize_t ignored = write(2, message + skip, sizeof message - 1 - skip);
  (void)ignored;
  _exit(130);
}

} // namespace

void install_interrupt_handler()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void set_progress_line_open(bool open) { progress_line_open = open ? 1 : 0; }

Output_file::Output_file(const std::string& path) : m_path(path == "-" ? "" : path)
{
  if (m_path.empty()) return;
  std::string target = m_path;
  bool in_place = false;
  struct stat link_info;
  if (lstat(m_path.c_str(), &link_info) == 0 && S_ISLNK(link_info.st_mode)) {
    // Renaming onto the link would replace the link: replace what it names, or
    // write through it when it names nothing yet.
    char resolved[PATH_MAX];
    if (realpath(m_path.c_str(), resolved)) target = resolved;
    else in_place = true;
  }
  struct stat info;
  const bool exists = stat(target.c_str(), &info) == 0;
  if (exists && S_ISDIR(info.st_mode)) throw Usage_error("cannot write " + m_path + ": it is a directory");
  if (in_place || (exists && !S_ISREG(info.st_mode))) { // a device, a FIFO, a dangling link: written in place
    m_file.open(target, std::ios::binary);
    if (!m_file) throw Usage_error("cannot write " + m_path + ": cannot open it for writing");
    return;
  }
  m_temporary = target + ".part" + std::to_string(static_cast<long>(getpid()));
  m_target = target;
  // Registered before it exists: a signal between the two finds nothing to remove.
  m_slot = register_temporary(m_temporary);
  m_file.open(m_temporary, std::ios::binary);
  if (!m_file) {
    unregister_temporary(m_slot);
    throw Usage_error("cannot write " + m_path + ": cannot create a file in its folder");
  }
}

Output_file::~Output_file()
{
  if (!m_path.empty() && !m_committed) {
    m_file.close();
    if (!m_temporary.empty()) std::remove(m_temporary.c_str());
  }
  unregister_temporary(m_slot);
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
  if (m_temporary.empty()) { // written in place
    m_committed = true;
    return;
  }
  if (std::rename(m_temporary.c_str(), m_target.c_str()) != 0)
    throw Usage_error("cannot write " + m_path + ": cannot rename the temporary file into place");
  // Renamed: the temporary name no longer exists and must not be unlinked.
  unregister_temporary(m_slot);
  m_slot = -1;
  m_committed = true;
}

} // namespace toposig
