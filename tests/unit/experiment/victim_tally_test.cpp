// Victims by one rule (docs/architecture.md §9): a valid pair in view is found whatever the
// agent says, and the victim output is scored as a classifier of the pair it judges.
#include "engine/experiment/victim_tally.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sar::experiment
