#pragma once
// Whole text files: written atomically (summary.json, the resolved case, results.xdmf, the
// sweep's table and markers) and read back.

#include <filesystem>
#include <string>

namespace periship::io {

// Writes `text` to path + ".tmp", then renames it over `path`, so a reader (or a killed run)
// never sees a half-written file. Throws std::runtime_error naming the path on failure.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);
// The whole file as text; empty when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace periship::io
