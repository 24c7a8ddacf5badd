#pragma once
// A step as an ordered list of named stages, built once from the case (as Box2D v3 lists its
// solver stages and LAMMPS orders its fix hooks): a stage the case does not call for is not in
// the list, so no pass tests a flag for it. Each stage names its --profile row, the ledger
// terms it books, the history columns it adds to its run's table, and the key under which it
// saves and restores its own state; a checkpoint is the collection of those keyed entries
// (run/checkpoint.hpp).
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "peri/stage_profile.hpp"

namespace periship::peri {

// Where a stage writes its state and reads it back: named flat arrays, each name prefixed
// with the stage's key (Stages::save and restore set it). Each read throws naming the entry
// when it is missing or (with `expected` >= 0) of another length.
class StateOut {
 public:
  virtual ~StateOut() = default;
  template <class T>
  void put(const std::string& name, std::span<const T> v) {
    write(prefix + name, v);
  }
  void put(const std::string& name, double v) { write(prefix + name, std::span<const double>(&v, 1)); }
  std::string prefix;

 protected:
  virtual void write(const std::string& name, std::span<const double> v) = 0;
  virtual void write(const std::string& name, std::span<const float> v) = 0;
  virtual void write(const std::string& name, std::span<const std::int64_t> v) = 0;
};
class StateIn {
 public:
  virtual ~StateIn() = default;
  std::vector<double> doubles(const std::string& name, std::int64_t expected = -1) const {
    return read_doubles(prefix + name, expected);
  }
  std::vector<float> floats(const std::string& name, std::int64_t expected = -1) const {
    return read_floats(prefix + name, expected);
  }
  std::vector<std::int64_t> int64s(const std::string& name, std::int64_t expected = -1) const {
    return read_int64s(prefix + name, expected);
  }
  bool has(const std::string& name) const { return exists(prefix + name); }
  double scalar(const std::string& name) const { return doubles(name, 1)[0]; }
  mutable std::string prefix;

 protected:
  virtual std::vector<double> read_doubles(const std::string& name, std::int64_t expected) const = 0;
  virtual std::vector<float> read_floats(const std::string& name, std::int64_t expected) const = 0;
  virtual std::vector<std::int64_t> read_int64s(const std::string& name, std::int64_t expected) const = 0;
  virtual bool exists(const std::string& name) const = 0;
};

// A history column a stage adds to its run's table: its name and its value at a history row.
struct HistoryColumn {
  std::string name;
  std::function<double()> value;
};

struct Stage {
  std::string name;  // its --profile row
  std::function<void(double dt)> run;
  std::vector<std::string> ledger_terms{};  // what it books in the ledger (peri/ledger.hpp)
  std::string key{};                        // its checkpoint entries' prefix; empty: no state of its own
  std::function<void(StateOut&)> save{};
  std::function<void(const StateIn&)> restore{};
  std::vector<HistoryColumn> columns{};  // absent with the stage, so a run records only what it simulates
};

class Stages {
 public:
  void add(Stage s) { list_.push_back(std::move(s)); }
  void append(const Stages& more) { list_.insert(list_.end(), more.list_.begin(), more.list_.end()); }
  // Runs every stage in order, each timed into `profile` under its name (null: untimed).
  void run(double dt, StageProfile* profile) const {
    for (const Stage& s : list_) {
      ScopedStage timed(profile, s.name.c_str());
      s.run(dt);
    }
  }
  // Every stage's state under "<key>.<entry>", in stage order; restore in the same order (a
  // stage may read what an earlier one restored, e.g. the ship's kinematics its body).
  void save(StateOut& out) const { each_keyed(&Stage::save, out); }
  void restore(const StateIn& in) const { each_keyed(&Stage::restore, in); }
  // Every stage's history columns, in stage order, and their values now (appended to `row`).
  std::vector<std::string> column_names() const {
    std::vector<std::string> names;
    for (const Stage& s : list_)
      for (const HistoryColumn& c : s.columns) names.push_back(c.name);
    return names;
  }
  void record(std::vector<double>& row) const {
    for (const Stage& s : list_)
      for (const HistoryColumn& c : s.columns) row.push_back(c.value());
  }
  // One line per stage: "name [ledger terms] {key} (columns)", for the design notes and the tests.
  std::string describe() const;
  const std::vector<Stage>& list() const { return list_; }

 private:
  // Calls each stage's save or restore that it has, under its key.
  template <class Call, class Archive>
  void each_keyed(Call Stage::*call, Archive& archive) const {
    for (const Stage& s : list_)
      if (s.*call) {
        archive.prefix = s.key + ".";
        (s.*call)(archive);
      }
    archive.prefix.clear();
  }
  std::vector<Stage> list_;
};

}  // namespace periship::peri
