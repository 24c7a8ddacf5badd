#pragma once
// Files and folders the tests write in the system's temp folder: named per test process (two
// test runs on one machine must not share, and no test may read what an earlier run left),
// and removed when the test program ends, unless PERISHIP_KEEP_TEST_FILES is set (to look at
// what a failing test wrote). A program that aborts (the fuzz test's watchdog) keeps them.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace periship::test {

class TempFiles {
 public:
  static TempFiles& instance() {
    static TempFiles files;
    return files;
  }
  void add(const std::filesystem::path& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    paths_.push_back(p);
  }
  ~TempFiles() {
    if (std::getenv("PERISHIP_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    for (const auto& p : paths_) std::filesystem::remove_all(p, ignored);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> paths_;
};

// TEMP/<prefix><pid>_<name>, removed when the program ends.
inline std::filesystem::path temp_path(const std::string& prefix, const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()) + "_" + name);
  TempFiles::instance().add(p);
  return p;
}

}  // namespace periship::test
