// The optional direct effects (physics/OptionalEffect.hpp): every registered one gets its switch,
// off by default, and its section in the case schema, its values in the scene and its term in the
// model's list; and an effect that exists only in a scene (declared here, registered nowhere) is
// summed into F_c and the stress by the model with no other code (each term's Newton-matrix part is
// checked against finite differences in test_pair_terms.cpp and test_physics_jacobians.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "TestScenes.hpp"
#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressScale.hpp"
#include "shearjam/physics/OptionalEffect.hpp"

namespace shearjam {
namespace {

TEST(OptionalEffects, EachHasAnOffSwitchASectionAValueForEveryKeyAndATerm) {
  const io::Schema& schema = app::caseSchema();
  ASSERT_FALSE(optionalEffects().empty());
  for (const OptionalEffect& effect : optionalEffects()) {
    SCOPED_TRACE(effect.name);
    const io::ParameterDecl* sw = schema.find("effects", effect.name);
    ASSERT_NE(sw, nullptr);
    EXPECT_EQ(sw->type, ParamType::Boolean);
    EXPECT_EQ(sw->defaultValue, "off");
    ASSERT_NE(schema.findSection(effect.name), nullptr);
    EXPECT_EQ(schema.parametersOf(effect.name).size(), effect.parameters.size());

    // Off: not in the scene, not in the list, and its section is refused.
    const Scene off = testing::userDefaults().scene;
    EXPECT_EQ(off.optionalEffect(effect.name), nullptr);
    const auto offNames = ActiveTerms(off).names();
    EXPECT_EQ(std::count(offNames.begin(), offNames.end(), effect.name), 0);
    const ParameterDecl& first = effect.parameters.front();
    EXPECT_THROW(testing::userDefaults({effect.name + "." + first.key + "=" + *first.defaultValue}), InputError);

    // On: every key's value in the scene (a given one as given), and its term last in the list.
    const std::string given = first.key + "=" + std::to_string(2 * declaredDefault(effect.parameters, effect.name, first.key));
    const Scene on = testing::userDefaults({"effects." + effect.name + "=on", effect.name + "." + given}).scene;
    const OptionalEffectSetting* setting = on.optionalEffect(effect.name);
    ASSERT_NE(setting, nullptr);
    EXPECT_EQ(setting->effect, &effect);
    for (const ParameterDecl& d : effect.parameters) {
      const Real expected = declaredDefault(effect.parameters, effect.name, d.key) * (&d == &first ? 2 : 1);
      EXPECT_DOUBLE_EQ(setting->values(d.key), expected) << d.key;
    }
    const ActiveTerms terms(on);
    EXPECT_EQ(terms.names().back(), effect.name);
    EXPECT_TRUE(terms.hasSource(StressSource::NonContact));
  }
}

// A constant attraction of magnitude c between surfaces closer than w: central, no torque, no
// state. It is declared in this file alone and put into the scene directly.
class ConstantAttraction final : public DirectPairTerm {
 public:
  ConstantAttraction(Real c, Real w) : c_(c), w_(w) {}
  std::string_view name() const override { return "constant_attraction"; }
  Real reducedRange(Real smallestRadius) const override { return w_ / smallestRadius; }
  StressSource stressSource() const override { return StressSource::NonContact; }
  bool acts(const PairGeometry& g) const override { return g.gap < w_; }
  PairVector force(const PairState& p) const override { return centralPairForce(c_ * p.geometry.n); }
  // F_i = c n: d(F_i)/d(r_ij) = (c / r) t t^T.
  void addJacobian(const PairState& p, PairForceJacobian& J) const override {
    const Eigen::Vector2d t(p.geometry.t.x, p.geometry.t.y);
    J.force += (c_ / p.geometry.distance) * t * t.transpose();
  }

 private:
  Real c_, w_;
};

OptionalEffect constantAttraction() {
  return {.name = "constant_attraction",
          .what = "a constant attraction",
          .sectionHelp = "",
          .parameters = {realParameter("constant_attraction", "force", "F0", "0.3", 0, 10, "c"),
                         realParameter("constant_attraction", "range", "a", "0.2", 0, 1, "w")},
          .makeTerm = [](const EffectValues& v) -> std::unique_ptr<const DirectPairTerm> {
            return std::make_unique<const ConstantAttraction>(v("force"), v("range"));
          }};
}

TEST(OptionalEffects, AnEffectDeclaredOnlyInTheSceneActsInTheModel) {
  const OptionalEffect effect = constantAttraction();
  Scene scene;
  scene.lx = scene.ly = 20;
  scene.radius = {1, 1.4};
  scene = testing::withUserEffects(scene, {"effects.lubrication=off", "effects.contact=off", "effects.friction=off"});
  EffectValues values;
  values.set("force", 0.3);
  values.set("range", 0.2);
  scene.optional.push_back({&effect, values});
  StressControlledModel model(scene);
  ASSERT_NE(model.terms().find<ConstantAttraction>(), nullptr);

  const Real h = 0.1, angle = 0.4;
  const Vec2 n{std::cos(angle), std::sin(angle)};
  const std::vector<Real> y = model.makeState({{8, 8}, Vec2{8, 8} + (2.4 + h) * n}, {0, 0}, 0);
  model.setImposedStress(0);
  const Evaluation& e = model.evaluate(y.data());
  ASSERT_EQ(e.pairs.size(), 1u);
  EXPECT_NEAR(e.directForce(0), 0.3 * n.x, 1e-14);
  EXPECT_NEAR(e.directForce(1), 0.3 * n.y, 1e-14);
  EXPECT_EQ(e.directForce(3), -e.directForce(0));
  EXPECT_EQ(e.directForce(2), 0.0);
  // Its stresslet sym(r, c n) is the non-contact stress, and an attraction gives a negative pressure.
  const StressBreakdown s = computeStress(model.view(), e);
  const Real toStress = stressletToStress(model.box().area());
  EXPECT_NEAR(s.nonContact.xy, toStress * 0.3 * (2.4 + h) * n.x * n.y, 1e-14);
  EXPECT_EQ(s.contact.xy, 0.0);
  EXPECT_LT(s.pressure(), 0);
  // Beyond its range it is not felt.
  const std::vector<Real> far = model.makeState({{8, 8}, Vec2{8, 8} + (2.4 + 0.3) * n}, {0, 0}, 0);
  EXPECT_EQ(model.evaluate(far.data()).directForce.norm(), 0.0);
}

// An optional effect must report its stresslet apart from the contacts': a term that claims the
// contact source is refused when the list is built.
TEST(OptionalEffects, ATermClaimingTheContactSourceIsRefused) {
  class ClaimsContact final : public DirectPairTerm {
   public:
    std::string_view name() const override { return "claims_contact"; }
    Real reducedRange(Real) const override { return 0; }
    StressSource stressSource() const override { return StressSource::Contact; }
    bool acts(const PairGeometry&) const override { return false; }
    PairVector force(const PairState&) const override { return PairVector::Zero(); }
    void addJacobian(const PairState&, PairForceJacobian&) const override {}
  };
  const OptionalEffect effect{.name = "claims_contact",
                              .makeTerm = [](const EffectValues&) -> std::unique_ptr<const DirectPairTerm> {
                                return std::make_unique<const ClaimsContact>();
                              }};
  Scene scene = testing::userDefaults().scene;
  scene.optional.push_back({&effect, {}});
  EXPECT_THROW(ActiveTerms{scene}, std::logic_error);
}

}  // namespace
}  // namespace shearjam
