// Copyright (c) 2026 The Topological_signatures_3 authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef TOPOSIG_TEXT_INPUT_H
#define TOPOSIG_TEXT_INPUT_H

// Reading what the user gives as text: words, numbers, index lists and the
// files of one value a line, with messages that name the file, the line and
// the value; and the error that carries such a message.

#include <stdexcept>
#include <functional>
#include <fstream>
#include <istream>
#include <string>
#include <vector>

namespace toposig {

/// `text` with its control bytes but the newline written `\xNN`: what a message
/// quotes from a file can hold a NUL (which would end the message) or a
/// terminal escape.
std::string printable(const std::string& text);

/// The two lower-case hexadecimal digits of a byte ("1f").
std::string hex_byte(unsigned char byte);

/// A word of an input file, quoted for a message: "word", or its first 40 bytes
/// (not cutting a UTF-8 character) then "...": a binary file read as text can
/// hold one word of thousands of bytes.
std::string quoted(const std::string& word);

/// An error in the user's command line or input: printed as is, exit code 2.
struct Usage_error : std::runtime_error
{
  explicit Usage_error(const std::string& message) : std::runtime_error(printable(message)) {}
};

/// The items of a comma-separated list, in order, empty ones included: ""
/// gives one empty item, "a," two.
std::vector<std::string> comma_separated_items(const std::string& text);

/// Parses "3,7,10-12" into indices; each must be < `limit`.
std::vector<std::size_t> parse_index_list(const std::string& text, std::size_t limit, const std::string& what);

/// `path` opened for reading (binary when `binary`), or a Usage_error that says
/// why not: "cannot open KIND file PATH: it is a directory" (which an ifstream
/// opens, then fails to read), or ": no such file or no permission".
std::ifstream open_input_file(const std::string& path, const std::string& kind, bool binary = false);

/// Calls `use(word, where)` with the one word of each line of a text file that
/// has one (`#` starts a comment, blank lines are skipped); `where` is
/// "PATH line N", for messages.  A line of two words, a file that cannot be
/// opened ("cannot open KIND file PATH") or read: a Usage_error.
void for_each_line_word(const std::string& path, const std::string& kind,
                        const std::function<void(const std::string& word, const std::string& where)>& use);

/// The whole numbers of a file of one per line (as `for_each_line_word()`), each
/// in `[low, high]`; a message names a value `what` ("label", "vertex id") otherwise.
std::vector<long long> read_numbers_per_line(const std::string& path, const std::string& kind, const std::string& what,
                                             long long low, long long high);

/// Reads a vertex map: line k (as `for_each_line_word()`) is the 0-based index,
/// in a mesh of `target_vertices` vertices, of the image of vertex k of a mesh of
/// `source_vertices` vertices; one line for each source vertex.
std::vector<std::size_t> read_vertex_map(const std::string& path, std::size_t source_vertices,
                                         std::size_t target_vertices);

/// Reads vertex indices from a file, one per line (`#` starts a comment, blank
/// lines are ignored); each must be < `limit`.
std::vector<std::size_t> read_index_file(const std::string& path, std::size_t limit);

/// The bytes of `in` from its read position to its end (0 when the position is
/// unknown): what a header's announced sizes are checked against before allocating.
unsigned long long bytes_left(std::istream& in);

/// Throws a `Usage_error` when a header announces more elements than the `size`
/// bytes of its file: each element takes at least one byte in any encoding, so
/// more is a truncated or corrupt header (and would reserve gigabytes).
void refuse_more_elements_than_bytes(const std::string& path, unsigned long long announced, unsigned long long size);

/// Parses a whole number, with a message naming `what` when it is not one.
long long parse_integer(const std::string& text, const std::string& what);

/// Whether `text` starts with the UTF-8 byte order mark (3 bytes), which some
/// Windows tools write before the first line of a text file.
bool starts_with_byte_order_mark(const std::string& text);

/// "1 label", "2 labels": a count and its noun, for messages.
std::string counted(unsigned long long n, const std::string& singular, const std::string& plural);

} // namespace toposig

#endif // TOPOSIG_TEXT_INPUT_H
