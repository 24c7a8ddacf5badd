#pragma once
// One particle snapshot into results.h5: positions, displacements from the reference, damage.
#include <cstdint>
#include <vector>

#include "io/results_file.hpp"
#include "peri/solid.hpp"

namespace periship::app {

// The points at the given positions (x, y, z: one per point), e.g. a saved good state.
void write_snapshot(io::ResultsFile& out, const peri::Solid& solid, const std::vector<double>& x,
                    const std::vector<double>& y, const std::vector<double>& z, double t, std::int64_t step);
// The points where they are now.
inline void write_snapshot(io::ResultsFile& out, const peri::Solid& solid, double t, std::int64_t step) {
  write_snapshot(out, solid, solid.points.x, solid.points.y, solid.points.z, t, step);
}

}  // namespace periship::app
