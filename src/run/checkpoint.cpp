#include "run/checkpoint.hpp"

#include <signal.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "peri/bonds.hpp"
#include "scene/input_error.hpp"

namespace periship::run {
namespace fs = std::filesystem;

std::int64_t abort_at_step_from_environment() {
  const char* v = std::getenv("PERISHIP_ABORT_AT_STEP");
  if (!v || !*v) return 0;
  // Digits only (strtoll alone would take " 5", "+5", and clamp an overflow without a word).
  bool digits = true;
  for (const char* c = v; *c; ++c) digits = digits && *c >= '0' && *c <= '9';
  errno = 0;
  const long long n = digits ? std::strtoll(v, nullptr, 10) : 0;
  if (!digits || errno == ERANGE || n < 1)
    throw scene::InputError("PERISHIP_ABORT_AT_STEP", 0, "",
                            std::string("must be a step number >= 1 (got '") + v + "'); unset it for a normal run");
  return n;
}

void CheckpointClock::abort_run() {
  // SIGKILL cannot be caught: the run dies as under `kill -9`, with nothing flushed or closed.
  raise(SIGKILL);
  std::abort();  // not reached
}

// The layout of a checkpoint's entries and of the history tables they count rows of. Raised
// whenever a build files its state or its history otherwise (2: the hull's floe contacts; 3: the
// rigid floes that touch; 4: the bonds' inverse lengths; 5: the contacts' dissipated power; 6: the
// recycled floes), so that --resume refuses an older checkpoint by name instead of failing on a
// missing entry.
constexpr double kStateLayout = 6;

void save_position(io::StateWriter& w, const std::string& resolved_case, io::ResultsFile& out, std::int64_t step,
                   const std::vector<std::string>& tables) {
  w.put("state_layout", kStateLayout);
  w.put_text("resolved_case", resolved_case);
  w.put("step", static_cast<double>(step));
  w.put("snapshots", static_cast<double>(out.snapshot_count()));
  std::string names;
  std::vector<std::int64_t> rows;
  for (const auto& t : tables) {
    names += t + "\n";
    rows.push_back(out.history_rows(t));
  }
  w.put_text("history_tables", names);
  w.put("history_rows", std::span<const std::int64_t>(rows));
}

namespace {
// The first line where two texts differ, for the message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + " of case.resolved.yaml: the checkpoint has '" + (ga ? la : "") + "', this case '" +
             (gb ? lb : "") + "'";
  }
}
}  // namespace

RunPosition restore_position(const io::StateReader& r, const std::string& resolved_case, const fs::path& checkpoint) {
  const std::string saved = r.text("resolved_case");
  if (saved != resolved_case)
    throw scene::InputError(checkpoint.string(), 0, "--resume",
                            "the checkpoint belongs to another case (" + first_difference(saved, resolved_case) +
                                "); resume with the same case file and --set options, or start a new run");
  // Every checkpointed run has bonds, in slices of kSliceWidth points (peri/bonds.hpp); a
  // checkpoint without the entry is of a build that filed its state otherwise.
  if (!r.has("bonds.slice_width") || r.scalar("bonds.slice_width") != static_cast<double>(peri::kSliceWidth) ||
      !r.has("state_layout") || r.scalar("state_layout") != kStateLayout)
    throw scene::InputError(checkpoint.string(), 0, "--resume",
                            "the checkpoint was written by an older build of periship, which laid out its state "
                            "otherwise; run the case again with --overwrite");
  RunPosition at;
  at.step = static_cast<std::int64_t>(r.scalar("step"));
  at.snapshots = static_cast<std::int64_t>(r.scalar("snapshots"));
  const auto rows = r.int64s("history_rows");
  std::istringstream names(r.text("history_tables"));
  std::string t;
  for (std::size_t k = 0; std::getline(names, t) && k < rows.size(); ++k) at.history_rows.emplace_back(t, rows[k]);
  return at;
}

}  // namespace periship::run
