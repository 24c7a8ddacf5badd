#pragma once
// An in-memory archive, for the stages' (and their parts') save and restore in tests.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "peri/stage.hpp"

namespace periship::test {

struct MemoryState final : peri::StateOut, peri::StateIn {
  using peri::StateIn::has;
  std::map<std::string, std::vector<double>> d;
  std::map<std::string, std::vector<float>> f;
  std::map<std::string, std::vector<std::int64_t>> i;
  void write(const std::string& n, std::span<const double> v) override { d[n].assign(v.begin(), v.end()); }
  void write(const std::string& n, std::span<const float> v) override { f[n].assign(v.begin(), v.end()); }
  void write(const std::string& n, std::span<const std::int64_t> v) override { i[n].assign(v.begin(), v.end()); }
  std::vector<double> read_doubles(const std::string& n, std::int64_t) const override { return d.at(n); }
  std::vector<float> read_floats(const std::string& n, std::int64_t) const override { return f.at(n); }
  std::vector<std::int64_t> read_int64s(const std::string& n, std::int64_t) const override { return i.at(n); }
  bool exists(const std::string& n) const override { return d.count(n) || f.count(n) || i.count(n); }
};

}  // namespace periship::test
