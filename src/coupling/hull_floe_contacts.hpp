#pragma once
// The floes the hull meets: per step, the bodies of the points in hull contact (each floe of a
// rubble field is its own body, field/rubble_field.hpp; the fragments of a broken floe stay one
// body, so they count as that floe). An impact is a floe starting to touch the hull after at
// least a gap of steps without touching it, so that the chatter of its points, which make and
// break contact on the contact spring's period, counts as one impact. Every re-contact's gap is
// kept, so the count can be taken for any gap once the run is over.
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "coupling/hull_contact.hpp"

namespace periship::coupling {

class HullFloeContacts {
 public:
  // bodies: the body ids run from 0 to bodies - 1.
  explicit HullFloeContacts(std::size_t bodies) : last_(bodies, -1) {}

  // One step's contacts; body: the body of each point (peri::Particles::body).
  void add_step(const std::vector<HullContactPoint>& contacts, const std::vector<std::int32_t>& body);

  // A floe put back ahead as new (field/floe_recycler.hpp): its next contact counts as a floe
  // struck for the first time. Idempotent until that contact.
  void recycled(std::int32_t body) { last_.at(static_cast<std::size_t>(body)) = -1; }

  std::size_t in_contact() const { return now_; }       // floes touching the hull at the last step
  std::size_t floes_struck() const { return struck_; }  // distinct floes that have touched it
  // Contact onsets after at least gap_steps (>= 1) steps without contact, each floe's first included.
  long impacts(long gap_steps) const;
  long steps() const { return step_; }  // steps added
  double mean_in_contact() const { return step_ > 0 ? sum_now_ / static_cast<double>(step_) : 0.0; }

  // For checkpoints: the counts, the gaps and each floe's last step in contact as flat numbers, and back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  long step_ = 0;
  std::size_t struck_ = 0, now_ = 0;
  double sum_now_ = 0.0;
  std::map<long, long> gaps_;  // re-contacts: the steps without contact before them -> how many
  std::vector<long> last_;     // per body: the last step it touched the hull, -1: never
};

}  // namespace periship::coupling
