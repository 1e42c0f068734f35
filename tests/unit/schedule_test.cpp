// SPDX-License-Identifier: MIT
/// AnnealingSchedule: parsing, resolution of held and ramped temperatures, parent-first order,
/// and the rejections that name the path and segment.
#include "core/edwards/schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using core::edwards::parseSchedule;

namespace {

/// The message of the InputError that parsing `text` throws ("" if it does not throw).
std::string rejection(const std::string& text)
{
    try {
        parseSchedule(text, "s.ini");
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Schedule, ResolvesHeldAndRampedValuesAndOrdersParentsFirst)
{
    const auto s = parseSchedule("[schedule]\nsample-every = 7\n"
                                 "[path child]\nparent = root\nsegment = steps=10 T_star=->1e-3 ramp=linear\n"
                                 "segment = steps=4 T_aux=->1e-10\n"
                                 "[path root]  # a comment\nsegment = steps=100 T_star=1e-1 T_aux=1e-6\n",
                                 "s.ini");
    ASSERT_EQ(s.paths.size(), 2u);
    EXPECT_EQ(s.paths[0].name, "root");
    EXPECT_EQ(s.paths[1].name, "child");
    EXPECT_EQ(s.sampleEvery, 7);
    EXPECT_FALSE(s.isLeaf("root"));
    EXPECT_TRUE(s.isLeaf("child"));
    const auto& a = s.paths[1].segments[0];
    EXPECT_DOUBLE_EQ(a.tStarStart, 1e-1); // continues from the parent's end
    EXPECT_DOUBLE_EQ(a.tStarAt(5), 0.5 * (1e-1 + 1e-3));
    EXPECT_DOUBLE_EQ(a.tAuxAt(5), 1e-6); // omitted: held
    const auto& b = s.paths[1].segments[1];
    EXPECT_DOUBLE_EQ(b.tStarStart, 1e-3);
    EXPECT_NEAR(b.tAuxAt(2), 1e-8, 1e-22); // geometric midpoint of 1e-6 and 1e-10
    EXPECT_EQ(b.tAuxAt(4), 1e-10);         // end values exact
    EXPECT_EQ(s.paths[1].totalSteps(), 14);
}

TEST(Schedule, RejectsBadSchedulesNamingThePathAndSegment)
{
    EXPECT_NE(rejection("[path a]\nparent = b\nsegment = steps=1 T_star=1 T_aux=1\n"
                        "[path b]\nparent = a\nsegment = steps=1 T_star=1 T_aux=1\n")
                  .find("cycle"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nparent = x\nsegment = steps=1 T_star=1 T_aux=1\n").find("unknown parent 'x'"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=1 T_star=1 T_aux=1\nsegment = steps=2 T_star=0\n")
                  .find("path 'a' segment 2: T_star must be > 0"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=0 T_star=1 T_aux=1\n").find("path 'a' segment 1 is empty"), std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment =\n").find("segment 1 is empty"), std::string::npos);
    EXPECT_NE(rejection("[path a]\n").find("path 'a' has no segment"), std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=3 T_aux=1\n").find("needs T_star"), std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=3 T_star=1 T_aux=1\n[path b]\nparent=a\nsegment = steps=3 T_aux=-1->1\n")
                  .find("path 'b' segment 1: T_aux must be > 0"),
              std::string::npos);
    EXPECT_EQ(rejection("[path a]\nsegment = steps=3 T_star=1 T_aux=1\n"), "");
}

// Found by fuzzing (tests/fuzz/schedule_fuzz.cpp): the cycle walk followed a parent's unknown
// parent with std::map::at, and std::out_of_range escaped instead of an InputError.
TEST(Schedule, UnknownGrandparentIsAnInputError)
{
    EXPECT_NE(rejection("[path a]\nparent = b\nsegment = steps=1 T_star=1 T_aux=1\n"
                        "[path b]\nparent = c\nsegment = steps=1 T_star=1 T_aux=1\n")
                  .find("path 'b' has unknown parent 'c'"),
              std::string::npos);
}

// Found by fuzzing: seed = 6.7e94 was cast to uint64 (undefined behaviour). Steps and
// sample-every went through the same kind of cast.
TEST(Schedule, NumbersBeyondTheIntegerRangeAreRejected)
{
    EXPECT_NE(rejection("[path a]\nseed = 6.7e94\nsegment = steps=1 T_star=1 T_aux=1\n").find("seed = 6.7e94; allowed: an unsigned integer below 2^64"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nseed = 18446744073709551616\nsegment = steps=1 T_star=1 T_aux=1\n").find("below 2^64"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=1e300 T_star=1 T_aux=1\n").find("steps = 1e300 is out of range"), std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=-1e300 T_star=1 T_aux=1\n").find("steps = -1e300 is out of range"), std::string::npos);
    EXPECT_NE(rejection("[schedule]\nsample-every = 1e300\n[path a]\nsegment = steps=1 T_star=1 T_aux=1\n").find("sample-every = 1e300"),
              std::string::npos);
    EXPECT_NE(rejection("[path a]\nsegment = steps=1e15 T_star=1 T_aux=1\nsegment = steps=1 T_star=1 T_aux=1\n")
                  .find("path 'a' has 1000000000000001 steps; allowed: at most 1e15 in all"),
              std::string::npos);
    EXPECT_EQ(rejection("[path a]\nseed = 18446744073709549568\nsegment = steps=1e15 T_star=1 T_aux=1\n"), "");
}
