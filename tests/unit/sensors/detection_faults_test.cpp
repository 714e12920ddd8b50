// DetectionFaults: each fault's measured rate matches its setting within binomial error, the
// faults follow their seed and their saved state, made-up pairs are not genuine, and the
// confirmation holds a pair back until it has persisted.
#include "engine/sensors/detection_faults.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

using ::sar::test::paper_room;

CameraModel camera() { return CameraModel::from_config(KinectConfig{}); }

/// A frame with both tags of pairs 0 and 1 detected, genuinely.
SensorFrame frame_with_two_pairs() {
  SensorFrame f;
  for (const world::Tag& t : paper_room().tags) {
    if (t.pair != 0 && t.pair != 1) continue;
    TagDetection d;
    d.id = t.id;
    d.pair = t.pair;
    d.role = t.role;
    d.distance = 2.0;
    f.tags.push_back(d);
  }
  return f;
}

/// Within 4.5 standard deviations of a binomial proportion p over n trials.
void expect_rate(long hits, long n, double p, const char* what) {
  ASSERT_GT(n, 0) << what;
  const double measured = static_cast<double>(hits) / static_cast<double>(n);
  const double sigma = std::sqrt(p * (1 - p) / static_cast<double>(n));
  EXPECT_NEAR(measured, p, 4.5 * sigma + 1e-12) << what << ": " << hits << " of " << n;
}

/// Runs `frames` frames of the two-pair scene through faults.
void run(DetectionFaults& faults, int frames, std::vector<SensorFrame>* out = nullptr) {
  for (int i = 0; i < frames; ++i) {
    SensorFrame f = frame_with_two_pairs();
    faults.finish(f);
    if (out) out->push_back(f);
  }
}

TEST(DetectionFaults, OffTheyLeaveTheTagsAloneAndEveryPairIsGenuine) {
  DetectionFaults faults(DetectionConfig{}, paper_room(), camera(), 1);
  EXPECT_FALSE(faults.active());
  SensorFrame f = frame_with_two_pairs();
  const auto before = f.tags.size();
  faults.finish(f);
  EXPECT_EQ(f.tags.size(), before);
  EXPECT_EQ(f.pairs, (std::vector<int>{0, 1}));
  EXPECT_EQ(f.genuine_pairs, f.pairs);
  const std::string state = faults.state();
  EXPECT_EQ(state.substr(state.find(' ')), " 0 0 0 0 0 0 0 0 0 0 0 0") << "key, then zeros";
}

TEST(DetectionFaults, TheMeasuredMissRateMatchesItsSetting) {
  DetectionConfig c;
  c.miss_rate = 0.3;
  DetectionFaults faults(c, paper_room(), camera(), 7);
  run(faults, 5000);
  expect_rate(faults.counts().missed, faults.counts().detections, 0.3, "misses");
}

TEST(DetectionFaults, TheMeasuredMisclassificationRateMatchesItsSettingAndMakesPairsNotGenuine) {
  DetectionConfig c;
  c.misclassification_rate = 0.2;
  DetectionFaults faults(c, paper_room(), camera(), 8);
  std::vector<SensorFrame> frames;
  run(faults, 5000, &frames);
  expect_rate(faults.counts().misclassified, faults.counts().classified, 0.2, "misclassified");
  long made_up = 0;
  for (const SensorFrame& f : frames) {
    int relabelled = 0;
    for (const TagDetection& d : f.tags) {
      if (d.genuine) continue;
      ++relabelled;
      EXPECT_NE(paper_room().find_tag(d.id), nullptr) << "a misclassified tag keeps a world id";
    }
    EXPECT_EQ(f.tags.size(), 4U) << "misclassification drops nothing";
    for (int p : f.pairs)
      if (std::find(f.genuine_pairs.begin(), f.genuine_pairs.end(), p) == f.genuine_pairs.end())
        ++made_up;
    // A pair is genuine only with both its detections genuine.
    for (int p : f.genuine_pairs) {
      const world::TagPair& pr = paper_room().pairs[static_cast<std::size_t>(p)];
      for (int id : {pr.feature_id, pr.target_id})
        EXPECT_TRUE(std::any_of(f.tags.begin(), f.tags.end(),
                                [&](const TagDetection& d) { return d.id == id && d.genuine; }));
    }
  }
  EXPECT_GT(made_up, 0) << "some relabelled tag completes another pair";
}

TEST(DetectionFaults, TheMeasuredFalsePositiveRateMatchesItsSettingAndTheyAreNeverGenuine) {
  DetectionConfig c;
  c.false_positive_rate = 0.1;
  DetectionFaults faults(c, paper_room(), camera(), 9);
  std::vector<SensorFrame> frames;
  run(faults, 8000, &frames);
  expect_rate(faults.counts().false_positives, faults.counts().frames, 0.1, "false positives");
  EXPECT_EQ(faults.counts().false_kept, faults.counts().false_positives) << "world ids";
  long extra = 0;
  for (const SensorFrame& f : frames)
    for (const TagDetection& d : f.tags)
      if (!d.genuine) {
        ++extra;
        EXPECT_GE(d.center_px.x(), 0.0);
        EXPECT_LT(d.center_px.x(), 640.0);
        EXPECT_GE(d.distance, 1.0);
        EXPECT_LE(d.distance, 5.0);
      }
  EXPECT_EQ(extra, faults.counts().false_positives);
}

TEST(DetectionFaults, FalsePositivesOfAnyIdKeepOnlyTheWorldsOnes) {
  DetectionConfig c;
  c.false_positive_rate = 1.0;
  c.false_positive_ids = "any";
  DetectionFaults faults(c, paper_room(), camera(), 10);
  run(faults, 20000);
  // 20 of tag36h11's 587 ids are the world's.
  expect_rate(faults.counts().false_kept, faults.counts().false_positives, 20.0 / 587.0,
              "world ids among any ids");
}

TEST(DetectionFaults, DropoutsStartAtTheirRateAndLastTheirFrames) {
  DetectionConfig c;
  c.dropout_rate = 0.05;
  c.dropout_frames = 4;
  DetectionFaults faults(c, paper_room(), camera(), 11);
  std::vector<SensorFrame> frames;
  run(faults, 20000, &frames);
  expect_rate(faults.counts().dropouts, faults.counts().eligible, 0.05, "dropout starts");
  // Every run of empty frames is a whole number of dropouts, and a dropout is 4 frames.
  long runs = 0, blank = 0;
  int length = 0;
  for (const SensorFrame& f : frames) {
    if (f.tags.empty()) {
      ++length;
      ++blank;
      continue;
    }
    if (length > 0) {
      EXPECT_EQ(length % 4, 0) << "a dropout lasts 4 frames";
      ++runs;
    }
    length = 0;
  }
  EXPECT_GT(runs, 100);
  EXPECT_EQ(blank, faults.counts().dropout_frames);
}

TEST(DetectionFaults, TheSameSeedGivesTheSameFaultsAndAnotherSeedOthers) {
  DetectionConfig c;
  c.miss_rate = 0.2;
  c.misclassification_rate = 0.1;
  c.false_positive_rate = 0.1;
  c.dropout_rate = 0.05;
  const auto ids = [&](std::uint64_t seed) {
    DetectionFaults faults(c, paper_room(), camera(), seed);
    std::vector<SensorFrame> frames;
    run(faults, 300, &frames);
    std::string s;
    for (const SensorFrame& f : frames) {
      for (const TagDetection& d : f.tags) s += std::to_string(d.id) + (d.genuine ? "," : "*,");
      s += "|";
    }
    return s;
  };
  EXPECT_EQ(ids(3), ids(3));
  EXPECT_NE(ids(3), ids(4));
}

TEST(DetectionFaults, ASavedStateContinuesTheSameFaults) {
  DetectionConfig c;
  c.miss_rate = 0.3;
  c.dropout_rate = 0.1;
  c.confirm_frames = 2;
  DetectionFaults a(c, paper_room(), camera(), 5);
  run(a, 37);
  DetectionFaults b(c, paper_room(), camera(), 6);  // another seed: the state's key wins
  b.restore(a.state());
  std::vector<SensorFrame> fa, fb;
  run(a, 50, &fa);
  run(b, 50, &fb);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].pairs, fb[i].pairs) << i;
    EXPECT_EQ(fa[i].tags.size(), fb[i].tags.size()) << i;
  }
  EXPECT_THROW(b.restore("12 x"), InputError);
  EXPECT_THROW(b.restore("1 0 0"), InputError) << "no streaks for the world's 10 pairs";
}

TEST(DetectionFaults, ConfirmationHoldsAPairBackUntilItsSecondConsecutiveFrame) {
  DetectionConfig c;
  c.confirm_frames = 2;
  DetectionFaults faults(c, paper_room(), camera(), 1);
  SensorFrame f = frame_with_two_pairs();
  faults.finish(f);
  EXPECT_TRUE(f.pairs.empty()) << "the first frame only starts the streak";
  f = frame_with_two_pairs();
  faults.finish(f);
  EXPECT_EQ(f.pairs, (std::vector<int>{0, 1}));
  SensorFrame none;
  faults.finish(none);
  f = frame_with_two_pairs();
  faults.finish(f);
  EXPECT_TRUE(f.pairs.empty()) << "a gap starts the streak again";
}

TEST(SensorStreams, JoinAndSplitRoundTripAndTheNoiseAloneIsAsBefore) {
  const SensorStreams s{"1 2 3", "17", "4 0 0"};
  const SensorStreams t = SensorStreams::split(s.join());
  EXPECT_EQ(t.noise, "1 2 3");
  EXPECT_EQ(t.camera, "17");
  EXPECT_EQ(t.faults, "4 0 0");
  EXPECT_EQ((SensorStreams{"1 2 3", "", ""}.join()), "1 2 3");
  EXPECT_EQ((SensorStreams{"", "", ""}.join()), "");
  EXPECT_THROW(SensorStreams::split("x\nlidar 3"), InputError);
}

}  // namespace
}  // namespace sar::sensors
