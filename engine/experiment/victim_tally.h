#pragma once
/// VictimTally: the victims of one episode, counted by one rule for every agent
/// (docs/architecture.md §9).
///
/// - A valid pair is **found** when its feature and target tags are both detected in one frame
///   (sensors::Observation::pairs). The rule does not ask the agent: the random walk, frontier
///   and the learned agent are measured alike, and the victim reward is paid on it.
/// - A **sighting** is one step whose frames showed a pair (valid or not), one per pair in view.
///   For an agent with a victim classifier (the RL agent's victim output), the step's judged
///   pair — the nearest pair in view (sensors::nearest_pair), the one the state's tag inputs
///   describe — is also a classification, against the world's ground truth: a valid pair should
///   make the output say "victim" (above 0.5), an invalid one should not (0.5 or below). The
///   output is one number, so a second pair in view in the same step is sighted, not judged.
/// - A valid pair is **confirmed** when the output said "victim" at one of its sightings, so a
///   victim missed by the classifier says whether it was never seen or seen and not confirmed.
/// - With detection faults (sensors/detection_faults.h) a pair in view may be made up: a tag
///   misclassified or a false positive completes it. Only a **genuine** sighting (both
///   detections real) finds a pair, and the classifier is judged against the truth: the judged
///   pair is a victim when it is valid and genuine.
/// - A **victim report** is an agent's claim that a pair in view is a victim: for an agent with a
///   classifier, its output above 0.5 on the judged pair; for one without, every pair in view
///   the world lists as valid (it reads the ids and trusts them). A report is **false** when its
///   pair is not a valid pair genuinely in view (an invalid pair, or one a fault made up). One
///   rule for every arm; without faults only a classifier can report falsely.

#include <optional>
#include <vector>

#include "engine/sensors/tag_detector.h"
#include "engine/world/world.h"

namespace sar::experiment {

/// The victim output's threshold: above it the output says "victim here".
inline constexpr double kVictimThreshold = 0.5;

/// One pair's record in an episode.
struct PairRecord {
  int pair = -1;
  bool valid = false;
  bool found = false;      ///< seen (valid pairs only count as found)
  long first_seen = -1;    ///< step of the first sighting; -1 never, or before a restored snapshot
  int sightings = 0;       ///< steps that showed the pair
  int judged = 0;          ///< of them, steps the classifier judged it
  long confirmed_at = -1;  ///< first judged sighting with the output above 0.5; -1 never
};

/// The confusion counts of the victim output over sightings.
struct ClassifierCounts {
  int true_positives = 0;   ///< valid pair, output above 0.5
  int false_positives = 0;  ///< invalid pair, output above 0.5
  int false_negatives = 0;  ///< valid pair, output 0.5 or below
  int true_negatives = 0;   ///< invalid pair, output 0.5 or below

  /// Adds one sighting.
  void add(bool valid, double output);
  int sightings() const {
    return true_positives + false_positives + false_negatives + true_negatives;
  }
  /// TP / (TP + FP); none when the output never said "victim".
  std::optional<double> precision() const;
  /// TP / (TP + FN); none when no valid pair was sighted.
  std::optional<double> recall() const;
  ClassifierCounts& operator+=(const ClassifierCounts& o);
};

/// In a search world, a victim tag near a predictive feature (World::victim_radius): the lead a
/// searcher could exploit is the steps from the feature's first sighting to the victim's.
struct VictimLead {
  int victim = -1;         ///< the victim tag's id
  int feature = -1;        ///< of the predictive features near it, the one first seen (else any)
  long feature_seen = -1;  ///< step of that feature's first genuine sighting; -1 never
  long victim_seen = -1;   ///< step of the victim's; -1 never
};

/// The victims of the episode in progress (copyable). The world must outlive it.
class VictimTally {
 public:
  explicit VictimTally(const world::World& world);

  /// A new episode: nothing seen.
  void reset();
  /// The sightings of step `step`: `pairs` in view (ascending, as Observation::pairs), the one of
  /// them the classifier judged (-1 none) and its output for the step's state (none: the agent
  /// has no classifier). Returns how many valid pairs were found for the first time.
  int observe(long step, const std::vector<int>& pairs, int judged,
              std::optional<double> victim_output) {
    return observe(step, pairs, pairs, judged, victim_output);
  }
  /// The same, with `genuine` (ascending) the pairs of `pairs` that were genuinely in view.
  int observe(long step, const std::vector<int>& pairs, const std::vector<int>& genuine, int judged,
              std::optional<double> victim_output);
  /// The tags detected in step `step`: each world tag's first genuine sighting is kept.
  void observe_tags(long step, const std::vector<sensors::TagDetection>& tags);
  /// Continues an episode whose valid pairs `found` (in order of discovery) were found before a
  /// snapshot; their first sighting is unknown (-1), as is every tag's. Pairs must be valid pairs
  /// of the world.
  void restore(const std::vector<int>& found);
  /// Step of each world tag's first genuine sighting (-1 never), by index into World::tags.
  const std::vector<long>& tags_first_seen() const { return tag_seen_; }
  /// Every victim tag near a predictive feature, in the world's tag order (none without a
  /// victim_radius).
  std::vector<VictimLead> leads() const;

  /// Valid pairs found, in order of discovery.
  const std::vector<int>& found() const { return found_; }
  int pairs_found() const { return static_cast<int>(found_.size()); }
  /// Valid pairs the classifier confirmed at one of their sightings.
  int victims_confirmed() const { return confirmed_; }
  bool all_found() const { return pairs_found() >= valid_pairs_; }
  /// Every pair of the world, by index.
  const std::vector<PairRecord>& pairs() const { return records_; }
  /// The classifier over this episode's sightings (all zero for an agent without one).
  const ClassifierCounts& classifier() const { return counts_; }
  /// Victim reports (one per pair per step) and the false ones among them.
  long victim_reports() const { return reports_; }
  long false_reports() const { return false_reports_; }
  /// True once a classifier output was given for a judged sighting.
  bool has_classifier() const { return counts_.sightings() > 0; }
  const world::World& world() const { return *world_; }

 private:
  const world::World* world_;
  int valid_pairs_;
  std::vector<PairRecord> records_;
  std::vector<int> found_;
  std::vector<long> tag_seen_;
  int confirmed_ = 0;
  ClassifierCounts counts_;
  long reports_ = 0;
  long false_reports_ = 0;
};

}  // namespace sar::experiment
