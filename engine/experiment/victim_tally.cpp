#include "engine/experiment/victim_tally.h"

#include <algorithm>

#include "engine/core/error.h"

namespace sar::experiment {

void ClassifierCounts::add(bool valid, double output) {
  const bool victim = output > kVictimThreshold;
  if (valid)
    ++(victim ? true_positives : false_negatives);
  else
    ++(victim ? false_positives : true_negatives);
}

std::optional<double> ClassifierCounts::precision() const {
  const int said = true_positives + false_positives;
  if (said == 0) return std::nullopt;
  return static_cast<double>(true_positives) / said;
}

std::optional<double> ClassifierCounts::recall() const {
  const int valid = true_positives + false_negatives;
  if (valid == 0) return std::nullopt;
  return static_cast<double>(true_positives) / valid;
}

ClassifierCounts& ClassifierCounts::operator+=(const ClassifierCounts& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  true_negatives += o.true_negatives;
  return *this;
}

VictimTally::VictimTally(const world::World& world)
    : world_(&world), valid_pairs_(world.valid_pair_count()) {
  reset();
}

void VictimTally::reset() {
  records_.assign(world_->pairs.size(), PairRecord{});
  for (std::size_t p = 0; p < records_.size(); ++p) {
    records_[p].pair = static_cast<int>(p);
    records_[p].valid = world_->pairs[p].valid;
  }
  found_.clear();
  tag_seen_.assign(world_->tags.size(), -1);
  confirmed_ = 0;
  counts_ = ClassifierCounts{};
  reports_ = 0;
  false_reports_ = 0;
}

int VictimTally::observe(long step, const std::vector<int>& pairs, const std::vector<int>& genuine,
                         int judged, std::optional<double> victim_output) {
  int found = 0;
  for (int p : pairs) {
    if (p < 0 || p >= static_cast<int>(records_.size()))
      throw LogicError("VictimTally: pair " + std::to_string(p) + " is not a pair of the world");
    PairRecord& r = records_[static_cast<std::size_t>(p)];
    const bool real = std::binary_search(genuine.begin(), genuine.end(), p);
    const bool victim = r.valid && real;
    if (r.first_seen < 0 && !r.found && real) r.first_seen = step;
    ++r.sightings;
    if (victim && !r.found) {
      r.found = true;
      found_.push_back(p);
      ++found;
    }
    if (!victim_output) {
      // No classifier: every pair the world lists as valid is reported.
      if (r.valid) {
        ++reports_;
        if (!victim) ++false_reports_;
      }
      continue;
    }
    if (p != judged) continue;
    ++r.judged;
    counts_.add(victim, *victim_output);
    if (*victim_output > kVictimThreshold) {
      ++reports_;
      if (!victim) ++false_reports_;
    }
    if (victim && r.confirmed_at < 0 && *victim_output > kVictimThreshold) {
      r.confirmed_at = step;
      ++confirmed_;
    }
  }
  return found;
}

void VictimTally::observe_tags(long step, const std::vector<sensors::TagDetection>& tags) {
  for (const sensors::TagDetection& d : tags) {
    if (!d.genuine) continue;
    const world::Tag* t = world_->find_tag(d.id);
    if (!t) continue;
    long& seen = tag_seen_[static_cast<std::size_t>(t - world_->tags.data())];
    if (seen < 0) seen = step;
  }
}

std::vector<VictimLead> VictimTally::leads() const {
  std::vector<VictimLead> out;
  const world::World& w = *world_;
  if (w.victim_radius <= 0.0) return out;
  for (std::size_t v = 0; v < w.tags.size(); ++v) {
    if (w.tags[v].kind != world::TagKind::Victim) continue;
    VictimLead lead;
    lead.victim = w.tags[v].id;
    lead.victim_seen = tag_seen_[v];
    for (std::size_t f = 0; f < w.tags.size(); ++f) {
      const world::Tag& t = w.tags[f];
      if (t.kind != world::TagKind::Feature || !world::kFeatureClasses[t.feature_class].predictive)
        continue;
      if ((t.center.head<2>() - w.tags[v].center.head<2>()).norm() > w.victim_radius) continue;
      const long seen = tag_seen_[f];
      if (lead.feature < 0 || (seen >= 0 && (lead.feature_seen < 0 || seen < lead.feature_seen))) {
        lead.feature = t.id;
        lead.feature_seen = seen;
      }
    }
    if (lead.feature >= 0) out.push_back(lead);
  }
  return out;
}

void VictimTally::restore(const std::vector<int>& found) {
  reset();
  for (int p : found) {
    if (p < 0 || p >= static_cast<int>(records_.size()) ||
        !records_[static_cast<std::size_t>(p)].valid || records_[static_cast<std::size_t>(p)].found)
      throw LogicError("VictimTally::restore: pair " + std::to_string(p) +
                       " is not a valid pair of the world, or repeated");
    records_[static_cast<std::size_t>(p)].found = true;
    found_.push_back(p);
  }
}

}  // namespace sar::experiment
