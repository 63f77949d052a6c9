// Motion, the key poses baked into a refined path: it rebuilds only when its input changes, and
// then reuses its buffers.
#include <gtest/gtest.h>

#include <vector>

#include "motion/motion.h"
#include "support/alloc_counter.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::Random;

TEST(Subdivision, MotionRebuildsOnlyWhenItsInputChangesAndThenWithoutAllocating) {
    Random rng(59);
    std::vector<Pose> keys;
    for (int i = 0; i < 10; ++i)
        keys.push_back(rng.pose(4));
    const SubdivisionSettings settings{Scheme::Jarek, 4, 0.5};
    Motion motion;
    EXPECT_TRUE(motion.update(keys, true, Interpolation::Screw, settings));
    EXPECT_FALSE(motion.update(keys, true, Interpolation::Screw, settings));
    EXPECT_TRUE(motion.update(keys, false, Interpolation::Screw, settings));
    EXPECT_TRUE(motion.update(keys, false, Interpolation::Screw, {Scheme::BSpline, 4, 0.5}));
    keys[3].O.x += 0.5;  // a drag
    test::AllocationScope scope;
    EXPECT_TRUE(motion.update(keys, false, Interpolation::Screw, {Scheme::BSpline, 4, 0.5}));
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_EQ(motion.keyPoses()[3], keys[3]);
}
