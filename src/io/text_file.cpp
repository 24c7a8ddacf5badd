#include "io/text_file.hpp"

#include <unistd.h>  // fsync

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace periship::io {

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write '" + path.string() + "': " + what + ": " + std::strerror(err));
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail("cannot create '" + tmp.string() + "'", errno);
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  // fsync before rename, or a crash could leave the new name pointing at an empty file.
  const bool synced = written && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !synced || !closed) fail("write failed", err ? err : errno);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail("rename from '" + tmp.string() + "' failed", ec.value());
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace periship::io
