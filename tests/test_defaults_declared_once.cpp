// Defaults declared once: the settings structs take their default values from the declarations the
// case schema shows, so a default-constructed struct and a case file that sets nothing agree.
#include <gtest/gtest.h>

#include "UserDefaults.hpp"
#include "shearjam/geometry/RandomPacking.hpp"

namespace shearjam {
namespace {

TEST(DefaultsDeclaredOnce, EffectParametersAreTheSchemas) {
  const app::RunSetup user = testing::userDefaults();
  ASSERT_TRUE(user.scene.lubrication && user.scene.contact && user.scene.friction);
  EXPECT_EQ(LubricationParameters{}.regularisation, user.scene.lubrication->regularisation);
  EXPECT_EQ(LubricationParameters{}.cutoff, user.scene.lubrication->cutoff);
  EXPECT_EQ(NormalContactParameters{}.stiffness, user.scene.contact->stiffness);
  EXPECT_EQ(TangentialSpringParameters{}.relaxationTime, user.scene.friction->relaxationTime);
  EXPECT_EQ(TangentialSpringParameters{}.engagementOverlap, user.scene.friction->engagementOverlap);
  EXPECT_EQ(Scene{}.skin, user.scene.skin);
  // k_t defaults to 0.5 k_n, a rule of the case (RunSetup); the struct has no value of its own, and
  // a forgotten one is refused rather than used.
  EXPECT_EQ(user.scene.friction->stiffness, 0.5 * user.scene.contact->stiffness);
  EXPECT_THROW(TangentialSpring(TangentialSpringParameters{}), InputError);
}

TEST(DefaultsDeclaredOnce, IntegratorSettingsAreTheSchemas) {
  const integrate::IntegratorSettings s{}, user = testing::userDefaults().integrator;
  EXPECT_EQ(s.method, user.method);
  EXPECT_EQ(s.maxDisplacement, user.maxDisplacement);
  EXPECT_EQ(s.rtol, user.rtol);
  EXPECT_EQ(s.maxOrder, user.maxOrder);
  EXPECT_EQ(s.maxNonlinearIterations, user.maxNonlinearIterations);
  EXPECT_EQ(s.deltaGammaMaxSetup, user.deltaGammaMaxSetup);
  EXPECT_EQ(s.setupFrequency, user.setupFrequency);
  EXPECT_EQ(s.maxStep, user.maxStep);  // explicit_max_step applies to explicit Euler only
}

// Forward Euler's step bound follows the contact stiffness (its stability limit is ~ 1 / k_n):
// 1.5 / k_n unless the case gives one, which is 0.01 t0 at k_n = 150 where it was measured.
TEST(DefaultsDeclaredOnce, ExplicitEulerStepBoundFollowsTheStiffness) {
  const std::string euler = "integrator.method=explicit_euler";
  EXPECT_DOUBLE_EQ(testing::userDefaults({euler}).integrator.maxStep,
                   1.5 / testing::userDefaults().scene.contact->stiffness);
  EXPECT_DOUBLE_EQ(testing::userDefaults({euler, "contact.normal_stiffness=150"}).integrator.maxStep, 0.01);
  EXPECT_DOUBLE_EQ(testing::userDefaults({euler, "integrator.explicit_max_step=0.02"}).integrator.maxStep, 0.02);
  EXPECT_DOUBLE_EQ(testing::userDefaults({euler, "effects.contact=off", "effects.friction=off"}).integrator.maxStep, 0.01);
}

TEST(DefaultsDeclaredOnce, PlanTolerancesAndOutputAreTheSchemas) {
  const app::RunSetup user = testing::userDefaults();
  const StagePlan p{};
  EXPECT_EQ(p.stresses, user.plan.stresses);
  EXPECT_EQ(p.maxStageStrain, user.plan.maxStageStrain);
  EXPECT_EQ(p.maxStageTime, user.plan.maxStageTime);
  EXPECT_EQ(p.velocityThreshold, user.plan.velocityThreshold);
  EXPECT_EQ(p.rateThreshold, user.plan.rateThreshold);
  EXPECT_EQ(p.jamConfirmationTime, user.plan.jamConfirmationTime);
  EXPECT_EQ(p.sampleStrain, user.plan.sampleStrain);
  EXPECT_EQ(p.sampleSteps, user.plan.sampleSteps);
  EXPECT_EQ(p.maxSteps, user.plan.maxSteps);
  const ToleranceScales t{};
  EXPECT_EQ(t.position, user.tolerances.position);
  EXPECT_EQ(t.spring, user.tolerances.spring);
  EXPECT_EQ(t.imageShift, user.tolerances.imageShift);
  const app::OutputSettings o{};
  EXPECT_EQ(o.snapshotStrain, user.output.snapshotStrain);
  EXPECT_EQ(o.checkpointSteps, user.output.checkpointSteps);
}

// A case file without [system] keys gets the packing of PackingSettings' defaults, and the same
// number of particles as the built-in case.
TEST(DefaultsDeclaredOnce, PackingSettingsAreTheSchemasAndTheBuiltInCaseAgrees) {
  const io::Case empty = io::parseCaseText("", "empty", app::caseSchema());
  const io::Case builtIn = io::parseCaseText(app::kDefaultCase, "default case", app::caseSchema());
  const PackingSettings p{};
  EXPECT_EQ(p.particles, empty.integer("system", "particles"));
  EXPECT_EQ(p.particles, builtIn.integer("system", "particles"));
  EXPECT_EQ(p.areaFraction, empty.real("system", "area_fraction"));
  EXPECT_EQ(p.sizeRatio, empty.real("system", "size_ratio"));
  EXPECT_EQ(static_cast<long long>(p.seed), empty.integer("system", "seed"));
  EXPECT_EQ(p.minGap, empty.real("system", "min_gap"));
  EXPECT_EQ(p.relaxation, relaxationNamed(empty.string("system", "relaxation")));
}

}  // namespace
}  // namespace shearjam
