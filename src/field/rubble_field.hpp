#pragma once
// Ice rubble fields (paper section 4.1): a channel covered with convex floes from a Voronoi
// partition, shrunk about their centroids to the target concentration, and filled with
// lattice points through the thickness. Every floe is its own body, so no bond joins two floes.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "peri/particles.hpp"
#include "field/polygon2.hpp"

namespace periship::field {

enum class SeedPattern {
  Random,  // seeds uniform in the channel (a Poisson-Voronoi field, floe areas widely spread)
  Lloyd,   // seeds moved to their cell centroids a few times: a more regular field
};

struct RubbleSpec {
  Rect2 channel{0, 0, 50, 40};   // top view of the channel, m
  double thickness = 0.5;        // h, m (a whole number of spacings)
  double spacing = 0.25;         // lattice spacing dx, m
  double concentration = 0.8;    // C: ice area / channel area, in (0, 1]
  double mean_floe_area = 30.0;  // A, m^2
  double min_floe_area = 0.0;    // floes smaller than this are removed and the field redrawn, m^2
  SeedPattern pattern = SeedPattern::Random;
  int lloyd_iterations = 5;       // pattern lloyd
  std::uint64_t seed = 1;         // random seed: the same seed gives the same field
  double bottom = -0.45;          // z of the floes' lower face, m (waterline - equilibrium draft)
  double contact_radius = 0.225;  // points of different floes start farther apart, m (the ice-ice contact distance)
  // A field that never ends (field/floe_recycler.hpp): floes wholly this far aft of the hull
  // come back in ahead, one channel length on; 0: off. Not used by the generator.
  double recycle_behind = 0.0;
};

// A field that cannot be built as asked (e.g. a concentration the gaps cannot reach).
class RubbleError : public std::invalid_argument {
 public:
  RubbleError(std::string key, const std::string& message) : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }  // the RubbleSpec field at fault
 private:
  std::string key_;
};

struct RubbleField {
  std::vector<std::vector<Point2>> sites;  // each floe's lattice columns (x, y), m
  double shrink_factor = 1.0;              // linear scale of every Voronoi cell about its centroid
  int layers = 0;                          // points through the thickness
  int draws = 0;                           // draws made to meet the mean area with min_floe_area
};

// Builds the field. Deterministic for a given spec. Throws RubbleError.
RubbleField generate_rubble(const RubbleSpec& spec);

// Adds the field's points, floe f tagged with body first_body + f. Returns the points added.
std::size_t fill_rubble(peri::Particles& p, const RubbleSpec& spec, const RubbleField& field, std::int32_t first_body);

// Statistics measured from the points (not from the polygons): a floe's area is its volume
// over the thickness.
struct RubbleStatistics {
  std::size_t floes = 0;
  double concentration = 0.0;                                              // sum of floe areas / channel area
  double mean_area = 0.0, std_area = 0.0, min_area = 0.0, max_area = 0.0;  // m^2
  std::vector<double> areas;                                               // per floe, m^2, ascending
  double min_gap = 0.0;                                                    // least distance between points of different floes, m
};
RubbleStatistics measure_rubble(const peri::Particles& p, std::int32_t first_body, std::size_t floes, const RubbleSpec& spec);

// Quantile q in [0, 1] of ascending values (linear interpolation).
double quantile(const std::vector<double>& ascending, double q);

}  // namespace periship::field
