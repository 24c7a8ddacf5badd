#pragma once
// Deterministic mutations for the fuzz test (a seeded std::mt19937_64, no libFuzzer), and a
// watchdog that turns a hang into a loud failure naming the input.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace periship::test {

// Values that break naive parsers: non-finite, huge, tiny, negative, malformed numbers, wrong units.
inline const std::vector<std::string>& nasty_values() {
  static const std::vector<std::string> v{"nan",
                                          "NaN",
                                          ".nan",
                                          "inf",
                                          "-inf",
                                          ".inf",
                                          "1e308",
                                          "-1e308",
                                          "1e309",
                                          "0",
                                          "-0",
                                          "-1",
                                          "1e-300",
                                          "-1e-320",
                                          "99999999999999999999999",
                                          "9223372036854775808",
                                          "-9223372036854775809",
                                          "0x10",
                                          "1e",
                                          ".",
                                          "-",
                                          "+-3",
                                          "",
                                          "~",
                                          "null",
                                          "[]",
                                          "{}",
                                          "[1, 2]",
                                          "[nan, 0, 0]",
                                          "1 m m",
                                          "5 kg",
                                          "3 parsecs",
                                          "1e400 m",
                                          "-1 m",
                                          "0 m",
                                          "1e-30 m",
                                          "1e30 m^2",
                                          "true",
                                          "yes",
                                          "\"\"",
                                          "&a",
                                          "*a",
                                          "!!binary x",
                                          "4294967296",
                                          "2147483648"};
  return v;
}

// Keys of the case format, so inserted keys sometimes hit real ones in the wrong place.
inline const std::vector<std::string>& case_keys() {
  static const std::vector<std::string> k{"name",
                                          "material",
                                          "youngs_modulus",
                                          "density",
                                          "failure",
                                          "bodies",
                                          "shape",
                                          "spacing",
                                          "min",
                                          "max",
                                          "centre",
                                          "radius",
                                          "length",
                                          "vertices_x",
                                          "vertices_y",
                                          "z_min",
                                          "z_max",
                                          "channel",
                                          "x_min",
                                          "y_min",
                                          "width",
                                          "thickness",
                                          "concentration",
                                          "mean_floe_area",
                                          "min_floe_area",
                                          "pattern",
                                          "lloyd_iterations",
                                          "seed",
                                          "contact_radius",
                                          "water",
                                          "level",
                                          "current",
                                          "drag",
                                          "buoyancy",
                                          "gravity",
                                          "contact",
                                          "ice_ice",
                                          "ice_skin_factor",
                                          "regions",
                                          "conditions",
                                          "region",
                                          "kind",
                                          "velocity",
                                          "force",
                                          "force_density",
                                          "components",
                                          "ramp_time",
                                          "solver",
                                          "method",
                                          "time_step",
                                          "end_time",
                                          "steps",
                                          "safety_factor",
                                          "stop_after_drop",
                                          "output",
                                          "history_every",
                                          "snapshots",
                                          "analysis",
                                          "ship",
                                          "hull",
                                          "path",
                                          "scale",
                                          "draft",
                                          "mode",
                                          "speed",
                                          "thrust",
                                          "thrust_curve",
                                          "resistance",
                                          "dofs",
                                          "start_x",
                                          "start_y",
                                          "kg",
                                          "gyration_radii",
                                          "derived",
                                          "safty_factor",
                                          "Spacing",
                                          "<<"};
  return k;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }

  // One to three stacked mutations; `text` says whether to favour line- and token-level ones.
  std::string mutate(std::string s, bool text) {
    const std::size_t n = 1 + below(3);
    for (std::size_t k = 0; k < n; ++k) s = once(std::move(s), text);
    return s;
  }

 private:
  std::string once(std::string s, bool text) {
    switch (below(text ? 11 : 7)) {
      case 0: {  // flip one bit
        if (s.empty()) return s;
        s[below(s.size())] ^= static_cast<char>(1u << below(8));
        return s;
      }
      case 1: {  // insert a byte (often a YAML or STL metacharacter)
        static const char chars[] = ":-[]{},#&*!|>'\"\n\t 0123456789.eE+\x7f\xff\0";
        static const std::string meta(chars, sizeof chars - 1);  // the NUL included
        const char c = below(2) ? meta[below(meta.size())] : static_cast<char>(below(256));
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(below(s.size() + 1)), c);
        return s;
      }
      case 2: {  // delete a run of bytes
        if (s.empty()) return s;
        const std::size_t at = below(s.size());
        s.erase(at, 1 + below(std::min<std::size_t>(16, s.size() - at)));
        return s;
      }
      case 3:  // truncate
        s.resize(below(s.size() + 1));
        return s;
      case 4: {  // overwrite 4 bytes with a nasty binary word (counts, float NaN/inf, huge)
        static const std::uint32_t words[] = {0xffffffffu, 0x7fc00000u, 0x7f800000u, 0xff800000u, 0x7f7fffffu,
                                              0x80000000u, 0x00000000u, 0x3b9aca00u, 0x00000001u, 0x0000ffffu};
        if (s.size() < 4) return s;
        const std::uint32_t w = words[below(std::size(words))];
        // Often the binary STL triangle count (bytes 80-83), else anywhere.
        const std::size_t at = s.size() >= 84 && below(3) == 0 ? 80 : below(s.size() - 3);
        std::memcpy(s.data() + at, &w, 4);
        return s;
      }
      case 5: {  // duplicate a block of bytes
        if (s.empty()) return s;
        const std::size_t at = below(s.size()), len = 1 + below(std::min<std::size_t>(64, s.size() - at));
        s.insert(at, s.substr(at, len));
        return s;
      }
      case 6: {  // append garbage
        const std::size_t len = below(40);
        for (std::size_t i = 0; i < len; ++i) s.push_back(static_cast<char>(below(256)));
        return s;
      }
      case 7: {  // duplicate a line
        auto lines = split(s);
        if (lines.empty()) return s;
        const std::size_t i = below(lines.size());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(below(lines.size() + 1)), lines[i]);
        return join(lines);
      }
      case 8: {  // swap two lines (breaks indentation and order)
        auto lines = split(s);
        if (lines.size() < 2) return s;
        std::swap(lines[below(lines.size())], lines[below(lines.size())]);
        return join(lines);
      }
      case 9: {  // replace a number (or a value after ':') with a nasty value
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < s.size(); ++i)
          if ((std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-') &&
              (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty()) return s;
        const std::size_t at = pick(starts);
        std::size_t end = at + 1;
        while (end < s.size() &&
               (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '.' || s[end] == '-' || s[end] == '+'))
          ++end;
        s.replace(at, end - at, pick(nasty_values()));
        return s;
      }
      default: {  // insert a key line, known or made up, at a random indentation
        auto lines = split(s);
        std::string key = below(4) ? pick(case_keys()) : std::string(1 + below(8), static_cast<char>('a' + below(26)));
        const std::string line = std::string(2 * below(4), ' ') + (below(5) == 0 ? "- " : "") + key + ": " + pick(nasty_values());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(below(lines.size() + 1)), line);
        return join(lines);
      }
    }
  }

  static std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t nl = s.find('\n', start);
      if (nl == std::string::npos) {
        if (start < s.size()) out.push_back(s.substr(start));
        break;
      }
      out.push_back(s.substr(start, nl - start));
      start = nl + 1;
    }
    return out;
  }
  static std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }

  std::mt19937_64 rng_;
};

// Aborts the process, after saving the input being parsed, when one input takes longer than
// `limit`: a hang is then a failure that names its input instead of a stuck CI job.
class Watchdog {
 public:
  Watchdog(std::chrono::milliseconds limit, std::filesystem::path dump) : limit_(limit), dump_(std::move(dump)) {
    thread_ = std::thread([this] { watch(); });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void start(const std::string& what, const std::string& input) {
    std::lock_guard<std::mutex> lock(mutex_);
    what_ = what;
    input_ = input;
    started_ = std::chrono::steady_clock::now();
    busy_ = true;
  }
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = false;
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      cv_.wait_for(lock, std::chrono::milliseconds(100));
      if (busy_ && std::chrono::steady_clock::now() - started_ > limit_) {
        std::ofstream(dump_, std::ios::binary) << input_;
        std::fprintf(stderr, "fuzz: %s took longer than %lld ms; input saved to %s\n", what_.c_str(),
                     static_cast<long long>(limit_.count()), dump_.string().c_str());
        std::abort();
      }
    }
  }

  std::chrono::milliseconds limit_;
  std::filesystem::path dump_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread thread_;
  bool stop_ = false, busy_ = false;
  std::string what_, input_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace periship::test
