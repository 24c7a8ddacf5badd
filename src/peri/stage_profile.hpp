#pragma once
// Wall time per stage of a step, for `periship run --profile`: which stage takes what
// share of a substep. Off unless a run asks for it; then two clock reads per stage per step.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace periship::peri {

class StageProfile {
 public:
  // Adds `seconds` to the stage's total (stages keep the order they first appear in).
  void add(const std::string& stage, double seconds) {
    for (auto& [name, total] : totals_)
      if (name == stage) {
        total += seconds;
        return;
      }
    totals_.emplace_back(stage, seconds);
  }
  const std::vector<std::pair<std::string, double>>& totals() const { return totals_; }

 private:
  std::vector<std::pair<std::string, double>> totals_;
};

// Times the enclosing scope into `profile` under `stage`; does nothing when profile is null.
class ScopedStage {
 public:
  ScopedStage(StageProfile* profile, const char* stage) : profile_(profile), stage_(stage) {
    if (profile_) start_ = std::chrono::steady_clock::now();
  }
  ~ScopedStage() {
    if (profile_) profile_->add(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageProfile* profile_;
  const char* stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace periship::peri
