#include "bench/mass_properties.h"

#include <gtest/gtest.h>

using namespace forkbench;

TEST(MassProperties, BoxMatchesClosedForm) {
    SolidPart box{"b", PartShape::Box, 12.0, {1, 2, 3}, {0.3, 0.4, 0.5}};
    const MassProperties mp = calcSolidMassProperties(box);
    EXPECT_DOUBLE_EQ(mp.inertia_kgm2[0][0], 12.0 * (0.16 + 0.25) / 12);
    EXPECT_DOUBLE_EQ(mp.inertia_kgm2[1][1], 12.0 * (0.09 + 0.25) / 12);
    EXPECT_DOUBLE_EQ(mp.inertia_kgm2[2][2], 12.0 * (0.09 + 0.16) / 12);
}

TEST(MassProperties, TubeAboutItsAxisAndAcross) {
    SolidPart tube;
    tube.shape = PartShape::Tube;
    tube.mass_kg = 121;
    tube.radius_m = 0.4115;
    tube.inner_radius_m = 0.1905;
    tube.length_m = 0.252;
    tube.axis = 1;
    const MassProperties mp = calcSolidMassProperties(tube);
    const double r2 = 0.4115 * 0.4115 + 0.1905 * 0.1905;
    EXPECT_NEAR(mp.inertia_kgm2[1][1], 0.5 * 121 * r2, 1e-9);
    EXPECT_NEAR(mp.inertia_kgm2[0][0], 121 * (3 * r2 + 0.252 * 0.252) / 12, 1e-9);
}

TEST(MassProperties, TwoPointMassesGiveParallelAxisInertia) {
    SolidPart a{"a", PartShape::Point, 2.0, {1, 0, 0}};
    SolidPart b{"b", PartShape::Point, 2.0, {-1, 0, 0}};
    const MassProperties sum = combineMassProperties({calcSolidMassProperties(a), calcSolidMassProperties(b)});
    EXPECT_DOUBLE_EQ(sum.mass_kg, 4.0);
    EXPECT_DOUBLE_EQ(sum.com_m[0], 0.0);
    EXPECT_DOUBLE_EQ(sum.inertia_kgm2[0][0], 0.0);
    EXPECT_DOUBLE_EQ(sum.inertia_kgm2[1][1], 4.0);  // sum m d^2 = 2 * 1 + 2 * 1
    EXPECT_DOUBLE_EQ(sum.inertia_kgm2[2][2], 4.0);
}

TEST(MassProperties, NonPhysicalInertiaIsNamed) {
    Mat3d negative{{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    EXPECT_NE(checkInertiaPhysical(negative).find("not positive definite"), std::string::npos);
    Mat3d triangle{{{14, 0, 0}, {0, 14, 0}, {0, 0, 45}}};  // the printed Mevea tyre inertia
    EXPECT_NE(checkInertiaPhysical(triangle).find("triangle inequality"), std::string::npos);
    Mat3d good{{{2, 0, 0}, {0, 3, 0}, {0, 0, 4}}};
    EXPECT_EQ(checkInertiaPhysical(good), "");
}
