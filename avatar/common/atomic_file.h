#pragma once
// Files are written to a temporary sibling and renamed into place, so a reader (or a crash
// half-way) never sees a half-written file where a good one was.
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>

namespace likeness {

// Calls write(stream) on a temporary file next to `path`, then renames it over `path`.
// Throws likeness::Error naming the path if the directory is not writable or writing fails;
// the temporary is removed in that case and `path` is left as it was.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

void write_bytes_atomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);

// Reads a whole file; throws likeness::Error naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace likeness
