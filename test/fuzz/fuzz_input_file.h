// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_FUZZ_INPUT_FILE_H
#define TOPOSIG_FUZZ_INPUT_FILE_H

// toposig's readers take paths: the fuzzers write their input to a file of
// their own (one per process, so that fork mode's workers do not collide).

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

/// Writes the `size` bytes at `data` to /tmp/NAME_PID.EXTENSION (no dot
/// without an extension); returns the path, or an empty string on failure.
inline std::string write_fuzz_input(const std::string& name, const std::string& extension, const std::uint8_t* data,
                                    std::size_t size)
{
  const std::string path = "/tmp/" + name + "_" + std::to_string(static_cast<long>(getpid())) +
                           (extension.empty() ? "" : "." + extension);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return "";
  const bool written = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && written ? path : "";
}

#endif // TOPOSIG_FUZZ_INPUT_FILE_H
