#include "evmc/physics/core_model.h"
#include "evmc/physics/vec3.h"

#include <gtest/gtest.h>

using namespace evmc::physics;

TEST(CoreModel, PaperRodDemagnetizationAndApparentPermeability)
{
    EXPECT_NEAR(demagnetizingFactor(17.08), 0.0087, 0.0002); // 55.5 / 3.25
    EXPECT_DOUBLE_EQ(demagnetizingFactor(1.0), 1.0 / 3.0);
    EXPECT_GT(demagnetizingFactor(5), demagnetizingFactor(50));
    const PhysicalCore core{CoilSpec{}};
    EXPECT_NEAR(core.apparent_mu, 108, 3);
    EXPECT_NEAR(core.saturation_A_m, 0.49 / kMu0, 1);
}

TEST(CoreModel, SaturationLowersTheForceGainWithCurrent)
{
    const PhysicalCore core{CoilSpec{}};
    // Linear at small currents: the gain is mu_app^2.
    EXPECT_NEAR(core.forceScale(1e-4), core.apparent_mu * core.apparent_mu, 0.01 * core.apparent_mu * core.apparent_mu);
    double previous = 1e300;
    for (double i = 0.05; i <= 1.2; i += 0.05) {
        const double s = core.forceScale(i);
        EXPECT_LT(s, previous);
        previous = s;
    }
    // At 1.2 A the rod is saturated: M is within 1 % of Ms.
    EXPECT_GT(core.magnetization_A_m(1.2), 0.99 * core.saturation_A_m);
}
