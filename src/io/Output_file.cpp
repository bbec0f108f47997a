// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#include "Output_file.h"
#include "Text_input.h"

#include <cerrno>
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

namespace {

// The names of standard output itself: opening them would truncate (or, through
// a rename, replace) the file that standard output is redirected to.
bool names_standard_output(const std::string& path)
{
  return path == "-" || path == "/dev/stdout" || path == "/dev/fd/1" || path == "/proc/self/fd/1";
}

// The file that a chain of symbolic links ends at, existing or not (a relative
// link is relative to its own folder); the path itself when it is no link.
std::string link_target(std::string path)
{
  for (int hops = 0; hops < 40; ++hops) {
    struct stat info;
    if (lstat(path.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return path;
    char buffer[PATH_MAX];
    const ssize_t n = readlink(path.c_str(), buffer, sizeof buffer - 1);
    if (n <= 0) return path;
    std::string next(buffer, static_cast<std::size_t>(n));
    const std::size_t slash = path.find_last_of('/');
    if (next[0] != '/' && slash != std::string::npos) next = path.substr(0, slash + 1) + next;
    path = next;
  }
  throw Usage_error("cannot write " + path + ": too many levels of symbolic links");
}

} // namespace

Output_file::Output_file(const std::string& path) : m_path(names_standard_output(path) ? "" : path)
{
  if (m_path.empty()) return;
  // Renaming onto a link would replace the link: the file it names is replaced.
  const std::string target = link_target(m_path);
  struct stat info;
  const bool exists = stat(target.c_str(), &info) == 0;
  if (exists && S_ISDIR(info.st_mode)) throw Usage_error("cannot write " + m_path + ": it is a directory");
  if (exists && !S_ISREG(info.st_mode)) { // a device or a FIFO: written in place
    m_file.open(target, std::ios::binary);
    if (!m_file) throw Usage_error("cannot write " + m_path + ": cannot open it for writing");
    return;
  }
  // The process id and a counter: two outputs of one command never share a temporary.
  static int serial = 0;
  m_temporary = target + ".part" + std::to_string(static_cast<long>(getpid())) + (serial ? "." + std::to_string(serial) : "");
  ++serial;
  m_target = target;
  // Registered before it exists: a signal between the two finds nothing to remove.
  m_slot = register_temporary(m_temporary);
  m_file.open(m_temporary, std::ios::binary);
  if (!m_file) {
    unregister_temporary(m_slot);
    const std::size_t slash = target.find_last_of('/');
    const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : target.substr(0, slash);
    struct stat folder_info;
    const bool found = stat(folder.c_str(), &folder_info) == 0;
    if (!found && errno == ENOENT)
      throw Usage_error("cannot write " + m_path + ": its folder " + folder + " does not exist");
    if ((found && !S_ISDIR(folder_info.st_mode)) || (!found && errno == ENOTDIR))
      throw Usage_error("cannot write " + m_path + ": " + folder + " is not a folder");
    throw Usage_error("cannot write " + m_path + ": cannot create a file in its folder (no permission?)");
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
