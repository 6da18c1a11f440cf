// Which extensions a diagnosis tries on a vehicle: every one applies by default; tyre_liftoff
// only to a base model whose road profile is imposed (with tyre contacts lift-off is
// possible already), with the reason the progress line gives.
#include "bench/extensions/model_extension.h"

#include <gtest/gtest.h>

using namespace forkbench;

TEST(ExtensionApplicability, TyreLiftoffOnlyWithImposedExcitation) {
    const ModelExtension& liftoff = findExtension("tyre_liftoff");
    VehicleSpec vehicle;
    const TestDefinition test;
    vehicle.excitation = Excitation::Imposed;
    EXPECT_TRUE(liftoff.appliesTo(vehicle, test));
    EXPECT_FALSE(liftoff.whyNotApplicable(vehicle, test));
    vehicle.excitation = Excitation::Contact;
    EXPECT_FALSE(liftoff.appliesTo(vehicle, test));
    EXPECT_EQ(liftoff.whyNotApplicable(vehicle, test).value_or(""),
              "the base model's excitation is contact (lift-off is possible already)");
}

TEST(ExtensionApplicability, EveryOtherExtensionAppliesByDefault) {
    VehicleSpec vehicle;
    const TestDefinition test;
    for (const Excitation excitation : {Excitation::Contact, Excitation::Imposed}) {
        vehicle.excitation = excitation;
        for (const auto& e : extensionCatalogue()) {
            if (e->id() != "tyre_liftoff") {
                EXPECT_TRUE(e->appliesTo(vehicle, test)) << e->id() << " " << toString(excitation);
            }
        }
    }
}
