#pragma once
// Reading input files without trusting them: only regular files are read
// (a FIFO blocks until someone writes, a device such as /dev/zero never
// ends), and never more than a given number of bytes, checked before any
// allocation. Shared by every stage that reads user files (scene, colour).
#include <cstdint>
#include <istream>
#include <optional>
#include <string>

namespace valgus {

// Throws valgus::Error "path: no such file", "path: is a directory, not a
// file", "path: is not a regular file" or "path: cannot be read: <reason>".
void check_regular_file(const std::string& path);

// The whole file. Opens without blocking (a FIFO would wait for a writer),
// checks the opened file is regular and holds at most `max_bytes`, then reads
// exactly its size. Throws valgus::Error "path: ..." otherwise; `limit`
// names max_bytes in the message ("the memory limit of 2.0 GiB (--max-memory)").
std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& limit = "");

// The next line of `in` without its end of line, or nullopt at the end.
// A line longer than `max_chars` (/dev/zero has no line ends at all) throws
// valgus::Error "<where>: longer than N characters" after reading at most
// max_chars + 1 of them.
std::optional<std::string> read_line(std::istream& in, std::size_t max_chars, const std::string& where);

// "12.5 MiB": a byte count for messages.
std::string format_bytes(std::uint64_t bytes);

}  // namespace valgus
