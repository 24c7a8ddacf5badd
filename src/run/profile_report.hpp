#pragma once
// `periship run --profile`: the share of a step each stage took, on stderr and in summary.json
// ("profile": per stage, seconds and share of the run's wall time).
#include <cstdint>

#include "io/json.hpp"
#include "peri/stage_profile.hpp"

namespace periship::run {

void report_profile(const peri::StageProfile& profile, std::int64_t steps, double wall_seconds, io::Json& summary);

}  // namespace periship::run
