// Victims by one rule (docs/architecture.md §9): a valid pair in view is found whatever the
// agent says, and the victim output is scored as a classifier of the pair it judges.
#include "engine/experiment/victim_tally.h"

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

#include "tests/unit/experiment/episode_fixture.h"

namespace sar::experiment {
namespace {

// The paper's room: pairs 0, 3, 4, 7, 8 are valid; 1, 2, 5, 6, 9 are not.

TEST(VictimTally, AValidPairInViewIsFoundWhateverTheOutputSays) {
  VictimTally t(test::paper_room());
  EXPECT_EQ(t.observe(4, {0, 1}, 0, 0.1), 1);  // valid 0 found although the output says no
  EXPECT_EQ(t.observe(5, {0}, 0, 0.9), 0);     // found once
  EXPECT_EQ(t.observe(9, {3, 4}, -1, std::nullopt), 2);
  EXPECT_EQ(t.found(), (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(t.pairs_found(), 3);
  EXPECT_FALSE(t.all_found());
  EXPECT_FALSE(t.pairs()[1].found) << "an invalid pair is sighted, never found";
  EXPECT_EQ(t.pairs()[1].first_seen, 4);
  EXPECT_EQ(t.pairs()[0].first_seen, 4);
  EXPECT_EQ(t.pairs()[0].sightings, 2);
  EXPECT_EQ(t.pairs()[3].first_seen, 9);
  EXPECT_EQ(t.observe(12, {7, 8}, -1, std::nullopt), 2);
  EXPECT_TRUE(t.all_found());
}

TEST(VictimTally, PrecisionAndRecallCountEveryJudgedSightingAgainstTheGroundTruth) {
  VictimTally t(test::paper_room());
  t.observe(1, {0}, 0, 0.8);     // valid, said victim: TP
  t.observe(2, {0}, 0, 0.4);     // valid, said none: FN
  t.observe(3, {1}, 1, 0.7);     // invalid, said victim: FP
  t.observe(4, {2}, 2, 0.5);     // invalid, exactly 0.5 is "no victim": TN
  t.observe(5, {3, 5}, 5, 0.6);  // one output, about the nearer pair 5: FP; 3 sighted only
  t.observe(6, {4}, 4, 0.2);     // FN
  t.observe(7, {}, -1, 0.9);     // nothing in view: no sighting
  t.observe(8, {3}, 3, 0.9);     // TP
  const ClassifierCounts& c = t.classifier();
  EXPECT_EQ(c.true_positives, 2);
  EXPECT_EQ(c.false_positives, 2);
  EXPECT_EQ(c.false_negatives, 2);
  EXPECT_EQ(c.true_negatives, 1);
  EXPECT_EQ(c.sightings(), 7);
  ASSERT_TRUE(c.precision() && c.recall());
  EXPECT_DOUBLE_EQ(*c.precision(), 0.5);
  EXPECT_DOUBLE_EQ(*c.recall(), 0.5);
  // Confirmed: a valid pair the output called a victim at one of its judged sightings.
  EXPECT_EQ(t.victims_confirmed(), 2);  // 0 (step 1) and 3 (step 8); 4 seen, not confirmed
  EXPECT_EQ(t.pairs()[0].confirmed_at, 1);
  EXPECT_EQ(t.pairs()[3].confirmed_at, 8) << "step 5's output was about pair 5";
  EXPECT_EQ(t.pairs()[3].first_seen, 5);
  EXPECT_EQ(t.pairs()[3].sightings, 2);
  EXPECT_EQ(t.pairs()[3].judged, 1);
  EXPECT_EQ(t.pairs()[4].confirmed_at, -1);
  EXPECT_EQ(t.pairs()[4].first_seen, 6) << "seen and not confirmed, not never seen";
  EXPECT_EQ(t.pairs()[7].first_seen, -1);
  EXPECT_TRUE(t.has_classifier());
}

TEST(VictimTally, UndefinedRatiosAreNoneNotZero) {
  VictimTally t(test::paper_room());
  EXPECT_FALSE(t.classifier().precision());
  EXPECT_FALSE(t.classifier().recall());
  t.observe(1, {1}, 1, 0.2);  // one true negative: nothing said "victim", no valid pair seen
  EXPECT_FALSE(t.classifier().precision());
  EXPECT_FALSE(t.classifier().recall());
  t.observe(2, {0}, -1, std::nullopt);  // a baseline's sighting is no classification
  EXPECT_EQ(t.classifier().sightings(), 1);
}

TEST(VictimTally, ResetAndRestoreStartTheEpisodeOver) {
  VictimTally t(test::paper_room());
  t.observe(1, {0, 3}, 0, 0.9);
  t.reset();
  EXPECT_EQ(t.pairs_found(), 0);
  EXPECT_EQ(t.classifier().sightings(), 0);
  EXPECT_EQ(t.pairs()[0].first_seen, -1);
  t.restore({4, 0});
  EXPECT_EQ(t.found(), (std::vector<int>{4, 0}));
  EXPECT_TRUE(t.pairs()[4].found);
  EXPECT_EQ(t.pairs()[4].first_seen, -1) << "found before the snapshot: when is unknown";
  EXPECT_EQ(t.observe(3, {4}, -1, std::nullopt), 0) << "a restored pair is not found twice";
  EXPECT_THROW(t.restore({1}), LogicError);
}

/// Victim tag 300 at 1.5 m from blood feature 100 and 2.5 m from clothing feature 140; decoy 180
/// beside it; victim 301 far from every feature; victim_radius 2 m.
const world::World& search_room() {
  static const world::World w = world::parse_world(R"(name: search_room
walls:
  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [10.4, 0.2], height: 1.0}
  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}
tags:
  - {id: 100, on: north, face: -y, offset: -1.5}
  - {id: 140, on: north, face: -y, offset: 2.5}
  - {id: 180, on: north, face: -y, offset: 0.8}
  - {id: 300, on: north, face: -y, offset: 0.0, size: 0.1, z: 0.12}
  - {id: 301, on: south, face: +y, offset: 0.0, size: 0.1, z: 0.12}
victim_radius: 2.0
start: {x: 0.0, y: 0.0, yaw: 0.0}
)",
                                                   "search_room.yaml");
  return w;
}

sensors::TagDetection seen(int id, bool genuine = true) {
  sensors::TagDetection d;
  d.id = id;
  d.genuine = genuine;
  return d;
}

TEST(VictimTally, AVictimTagIsFoundWhenSeenAndItsLeadCountsFromItsFeaturesFirstSighting) {
  const world::World& w = search_room();
  EXPECT_DOUBLE_EQ(w.victim_radius, 2.0);
  VictimTally t(w);
  t.observe_tags(3, {seen(180), seen(100, false)});  // a made-up sighting is no sighting
  t.observe_tags(5, {seen(100)});
  t.observe_tags(7, {seen(100), seen(300)});
  EXPECT_EQ(t.observe(7, {w.find_tag(300)->pair}, -1, std::nullopt), 1);
  EXPECT_TRUE(t.all_found() == false);
  const std::vector<VictimLead> leads = t.leads();
  ASSERT_EQ(leads.size(), 1u) << "victim 301 lies near no feature; a decoy is no lead";
  EXPECT_EQ(leads[0].victim, 300);
  EXPECT_EQ(leads[0].feature, 100);  // clothing 140 lies 2.5 m away: not near
  EXPECT_EQ(leads[0].feature_seen, 5);
  EXPECT_EQ(leads[0].victim_seen, 7);
  EXPECT_EQ(t.tags_first_seen()[2], 3);  // the decoy
  t.reset();
  EXPECT_EQ(t.leads()[0].feature_seen, -1);
}

}  // namespace
}  // namespace sar::experiment
