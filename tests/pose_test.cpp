#include <gtest/gtest.h>

#include "pose.h"
#include "quaternion.h"

using namespace motionlab;

TEST(Pose, IdentityIsValid) {
    const Pose p = Pose::identity();
    EXPECT_TRUE(p.isValid());
    EXPECT_EQ(p.transformPoint(Vec3(1, 2, 3)), Vec3(1, 2, 3));
}
