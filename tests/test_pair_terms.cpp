// The effects as terms (physics/PairTerm.hpp, dynamics/ActiveTerms, dynamics/DirectForces): an effect
// that is off is not listed, the per-pair direct force the evaluation stores is the sum of the
// listed terms' forces, and each term's Newton-matrix part matches finite differences of its force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "TestScenes.hpp"
#include "shearjam/physics/NormalContact.hpp"
#include "shearjam/physics/Repulsion.hpp"

namespace shearjam {
namespace {

std::vector<std::string_view> namesOf(const std::vector<std::string>& overrides) {
  const Scene scene = testing::userDefaults(overrides).scene;
  return ActiveTerms(scene).names();
}

TEST(ActiveTerms, AnEffectThatIsOffIsNotListed) {
  using Names = std::vector<std::string_view>;
  // The user's defaults: lubrication, contacts, mu = infinity springs, no repulsion.
  EXPECT_EQ(namesOf({}), (Names{"lubrication", "contact", "friction"}));
  EXPECT_EQ(namesOf({"effects.friction=off"}), (Names{"lubrication", "contact"}));
  EXPECT_EQ(namesOf({"effects.lubrication=off", "effects.friction=off", "effects.repulsion=on"}),
            (Names{"contact", "repulsion"}));
  EXPECT_EQ(namesOf({"effects.contact=off", "effects.friction=off"}), (Names{"lubrication"}));

  const ActiveTerms off(testing::userDefaults({"effects.lubrication=off", "effects.friction=off"}).scene);
  EXPECT_EQ(off.lubrication(), nullptr);
  EXPECT_EQ(off.springs(), nullptr);
  EXPECT_EQ(off.find<RepulsionTerm>(), nullptr);
  EXPECT_NE(off.find<NormalContactTerm>(), nullptr);
  EXPECT_FALSE(off.hasSource(StressSource::NonContact));
  // The pair list's range: the longest of the listed terms' (contacts alone need none beyond the skin).
  EXPECT_EQ(off.reducedRange(1), 0.0);
  const ActiveTerms on(testing::userDefaults({"effects.repulsion=on", "repulsion.length=0.05"}).scene);
  EXPECT_DOUBLE_EQ(on.reducedRange(1), std::max(on.lubrication()->parameters().cutoff, 30 * 0.05));
}

// A dense random configuration with every direct effect (contacts, springs, repulsion) and strain.
struct DenseModel {
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
};

DenseModel denseModel() {
  Scene scene = testing::bidisperseScene(24, 0.82, 3);
  scene = testing::withUserEffects(scene, {"effects.repulsion=on", "repulsion.length=0.05"});
  DenseModel d;
  d.model = std::make_unique<StressControlledModel>(scene);
  const std::vector<Vec2> x =
      testing::partiallyRelaxed(scene, testing::randomPositions(scene, 3), 0.04, 200, 0.3);
  d.y = d.model->makeState(x, std::vector<Real>(x.size(), 0.0), 0.3);
  // Springs of either sign in every slot, so that the spring term has a force to add.
  const StateLayout& L = d.model->layout();
  for (Index s = 0; s < L.springCapacity; ++s) d.y[L.spring(s)] = 1e-3 * std::sin(1.7 * s + 0.4);
  d.model->setImposedStress(1);
  return d;
}

TEST(DirectForces, ThePairForceIsTheSumOfTheTermsAndFcIsItsAssembly) {
  DenseModel d = denseModel();
  const Evaluation& e = d.model->evaluate(d.y.data());
  const ActiveTerms& terms = d.model->terms();
  const SpringView springs = d.model->view().state.springView(d.y.data());
  Eigen::VectorXd assembled = Eigen::VectorXd::Zero(e.directForce.size());
  int contacts = 0, repelling = 0;
  ASSERT_EQ(e.direct.pair.size(), e.pairs.size());
  for (std::size_t k = 0; k < e.pairs.size(); ++k) {
    const PairGeometry& g = e.pairs[k];
    PairVector sum = PairVector::Zero();
    for (const auto& term : terms.direct())
      if (term->acts(g)) sum += term->force(springs.of(g, k));
    EXPECT_EQ(e.direct.pair[k].total, sum) << "pair " << k;  // the same sum, in the same order
    contacts += e.direct.pair[k].actedOnBy(StressSource::Contact);
    repelling += e.direct.pair[k].actedOnBy(StressSource::NonContact);
    assembled.segment<3>(3 * g.i) += sum.head<3>();
    assembled.segment<3>(3 * g.j) += sum.tail<3>();
  }
  EXPECT_GT(contacts, 5);
  EXPECT_GT(repelling, contacts);
  EXPECT_LT((assembled - e.directForce).norm(), 1e-13 * e.directForce.norm());
  // The stresslet sums are those of sym(r_ij, F_i) over the pairs.
  SymTensor2 all;
  for (std::size_t k = 0; k < e.pairs.size(); ++k)
    all += sym(e.pairs[k].r, Vec2{e.direct.pair[k].total(0), e.direct.pair[k].total(1)});
  SymTensor2 bySource;
  for (const SymTensor2& W : e.direct.stressletSum) bySource += W;
  EXPECT_NEAR(bySource.xy, all.xy, 1e-13 * std::abs(all.xx));
  EXPECT_NEAR(bySource.xx, all.xx, 1e-13 * std::abs(all.xx));
  EXPECT_NEAR(bySource.yy, all.yy, 1e-13 * std::abs(all.yy));
}

// Each direct term's addJacobian against central differences of its own force: in r_ij (the force
// on i and, through T_a = a_a tau, the torque row) and in s.
TEST(DirectForces, EachTermsJacobianMatchesFiniteDifferences) {
  const Scene scene = testing::userDefaults({"effects.repulsion=on", "repulsion.length=0.05"}).scene;
  const ActiveTerms terms(scene);
  // Apart (repulsion only), on the mu = infinity engagement ramp (d < d_e = 2e-4) and beyond it.
  const Real gaps[] = {0.02, -1e-4, -0.01};
  const Real s = 3e-3, step = 1e-8;
  int checked = 0;
  for (const auto& term : terms.direct())
    for (Real gap : gaps) {
      const Real ai = 1, aj = 1.4, angle = 0.7;
      const Vec2 r = (ai + aj + gap) * Vec2{std::cos(angle), std::sin(angle)};
      const PairGeometry g = testing::pairWithSeparation(r, ai, aj);
      if (!term->acts(g)) continue;
      ++checked;
      PairForceJacobian J;
      term->addJacobian(PairState{g, 0, s}, J);
      Eigen::Matrix2d fdForce;
      Eigen::RowVector2d fdTorque;
      for (int q = 0; q < 2; ++q) {
        Vec2 plus = r, minus = r;
        (q == 0 ? plus.x : plus.y) += step;
        (q == 0 ? minus.x : minus.y) -= step;
        const PairGeometry gp = testing::pairWithSeparation(plus, ai, aj), gm = testing::pairWithSeparation(minus, ai, aj);
        const PairVector fp = term->force(PairState{gp, 0, s}), fm = term->force(PairState{gm, 0, s});
        fdForce.col(q) = (fp.head<2>() - fm.head<2>()) / (2 * step);
        fdTorque(q) = (fp(2) - fm(2)) / (2 * step * ai);
        EXPECT_NEAR((fp(5) - fm(5)) / (2 * step * aj), fdTorque(q), 1e-6 * (1 + std::abs(fdTorque(q))));
      }
      const PairVector fs1 = term->force(PairState{g, 0, s + step}), fs0 = term->force(PairState{g, 0, s - step});
      const PairVector fdSpring = (fs1 - fs0) / (2 * step);
      const Real scale = 1 + fdForce.norm();
      EXPECT_LT((J.force - fdForce).norm(), 1e-6 * scale) << term->name() << " gap " << gap << "\n" << J.force << "\n" << fdForce;
      EXPECT_LT((J.torque - fdTorque).norm(), 1e-6 * scale) << term->name() << " gap " << gap;
      EXPECT_LT((J.bySpring - fdSpring).norm(), 1e-6 * (1 + fdSpring.norm())) << term->name() << " gap " << gap;
    }
  EXPECT_EQ(checked, 2 + 2 + 3);  // contact and spring in contact, repulsion at every gap
}

}  // namespace
}  // namespace shearjam
