// Playback over real frame times (viewer/playback.hpp): stepping lands on stored frames
// whatever their spacing; loop wraps, no loop stops; long gaps are bounded; speed scales.
#include <gtest/gtest.h>

#include "viewer/playback.hpp"

using namespace stripview;

namespace {
const std::vector<double> kTimes = {0.0, 0.1, 0.5, 0.55, 2.0};  // non-uniform on purpose
}

TEST(Playback, StepsLandOnStoredFramesWhateverTheirSpacing) {
    EXPECT_EQ(nextFrameTime(kTimes, 0.0), 0.1);
    EXPECT_EQ(nextFrameTime(kTimes, 0.3), 0.5);  // between frames: the next stored one
    EXPECT_EQ(nextFrameTime(kTimes, 0.5), 0.55);
    EXPECT_EQ(nextFrameTime(kTimes, 0.55), 2.0);
    EXPECT_EQ(nextFrameTime(kTimes, 2.0), 2.0);   // the last stays
    EXPECT_EQ(previousFrameTime(kTimes, 2.0), 0.55);
    EXPECT_EQ(previousFrameTime(kTimes, 0.3), 0.1);
    EXPECT_EQ(previousFrameTime(kTimes, 0.1), 0.0);
    EXPECT_EQ(previousFrameTime(kTimes, 0.0), 0.0);  // the first stays
    // A time a rounding error off a frame counts as that frame.
    EXPECT_EQ(nextFrameTime(kTimes, 0.5 - 1e-13), 0.55);
    EXPECT_EQ(previousFrameTime(kTimes, 0.5 + 1e-13), 0.1);
    // Every stored frame is visited in order, forward and back.
    double t = kTimes.front();
    for (size_t k = 1; k < kTimes.size(); ++k) EXPECT_EQ(t = nextFrameTime(kTimes, t), kTimes[k]);
    for (size_t k = kTimes.size() - 1; k-- > 0;) EXPECT_EQ(t = previousFrameTime(kTimes, t), kTimes[k]);
}

TEST(Playback, FrameAtOrAfter) {
    EXPECT_EQ(frameAtOrAfter(kTimes, -1), 0u);
    EXPECT_EQ(frameAtOrAfter(kTimes, 0.1), 1u);
    EXPECT_EQ(frameAtOrAfter(kTimes, 0.2), 2u);
    EXPECT_EQ(frameAtOrAfter(kTimes, 9), 4u);
}

TEST(Playback, LoopWrapsRoundAndNoLoopStopsAtTheLastFrame) {
    PlaybackStep s = advancePlayback(kTimes, 1.9, 0.2, 1, true);
    EXPECT_NEAR(s.time, 0.1, 1e-12);
    EXPECT_FALSE(s.stopped);
    s = advancePlayback(kTimes, 1.9, 0.2, 1, false);
    EXPECT_EQ(s.time, 2.0);
    EXPECT_TRUE(s.stopped);
    s = advancePlayback(kTimes, 1.0, 0.2, 1, false);
    EXPECT_NEAR(s.time, 1.2, 1e-12);
    EXPECT_FALSE(s.stopped);
    // One frame only: nothing to loop over, it stops.
    s = advancePlayback({3.0}, 3.0, 0.1, 1, true);
    EXPECT_EQ(s.time, 3.0);
    EXPECT_TRUE(s.stopped);
}

TEST(Playback, SpeedScalesAndLongGapsAreBounded) {
    EXPECT_NEAR(advancePlayback(kTimes, 0, 0.1, 2, true).time, 0.2, 1e-12);
    EXPECT_NEAR(advancePlayback(kTimes, 0, 0.1, 0.5, true).time, 0.05, 1e-12);
    EXPECT_NEAR(advancePlayback(kTimes, 0, 30, 1, true).time, kMaxTickSeconds, 1e-12);  // a background tab
    EXPECT_EQ(advancePlayback(kTimes, 0.3, -5, 1, true).time, 0.3);  // a clock going back
}
