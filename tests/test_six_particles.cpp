// The worked example tests/data/six_particles.json (an independent numpy transcription of model.md,
// see tests/data/make_six_particles.py) reproduced end to end: pairs, R, forcing, both solves,
// stresses, shear rate, velocities and spring rates.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "shearjam/dynamics/StressBreakdown.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/io/Json.hpp"

namespace shearjam {
namespace {

constexpr Real kTolerance = 1e-10;  // relative, with a floor of kTolerance * scale of the quantity

io::Json loadReference() {
  std::ifstream in(std::string(SHEARJAM_REFERENCE_DIR) + "/six_particles.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return io::parseJson(ss.str(), "six_particles.json");
}

void expectClose(Real actual, Real expected, Real scale, const std::string& what) {
  EXPECT_NEAR(actual, expected, kTolerance * std::max(std::abs(expected), scale)) << what;
}

class SixParticles : public ::testing::Test {
 protected:
  void SetUp() override {
    ref = loadReference();
    const auto& in = ref.at("inputs");
    Scene scene;
    scene.lx = in.at("box")[0].get<double>();
    scene.ly = in.at("box")[1].get<double>();
    for (std::size_t i = 0; i < in.at("radii").size(); ++i) scene.radius.push_back(in.at("radii")[i].get<double>());
    scene.lubrication = LubricationParameters{in.at("lubrication").at("delta").get<double>(),
                                              in.at("lubrication").at("cutoff").get<double>()};
    scene.contact = NormalContactParameters{in.at("contact").at("kn").get<double>()};
    // The reference's own values, not a user's defaults: its formulas have no engagement ramp.
    scene.friction = TangentialSpringParameters{in.at("contact").at("kt").get<double>(),
                                                std::numeric_limits<Real>::infinity(), 1e-3, 0};
    scene.skin = 0.3;  // the 8 x 8 box allows a list distance below 4
    model = std::make_unique<StressControlledModel>(scene);
    std::vector<Vec2> x;
    for (std::size_t i = 0; i < in.at("positions").size(); ++i)
      x.push_back({in.at("positions")[i][0].get<double>(), in.at("positions")[i][1].get<double>()});
    y = model->makeState(x, std::vector<Real>(x.size(), 0.0), in.at("strain").get<double>());
    const auto& pairs = model->pairList().pairs();
    const auto& springs = in.at("springs");
    for (std::size_t s = 0; s < springs.size(); ++s) {
      const PairIndex p{static_cast<int>(springs[s].at("i").get<double>()),
                        static_cast<int>(springs[s].at("j").get<double>())};
      const auto it = std::find(pairs.begin(), pairs.end(), p);
      ASSERT_NE(it, pairs.end());
      y[model->layout().spring(model->springSlots().slotOf()[it - pairs.begin()])] = springs[s].at("s").get<double>();
    }
    model->setImposedStress(in.at("imposed_sigma_xy").get<double>());
  }

  void expectVector(const Eigen::VectorXd& actual, const io::Json& expected, const std::string& what) {
    ASSERT_EQ(static_cast<std::size_t>(actual.size()), expected.size()) << what;
    Real scale = 0;
    for (std::size_t k = 0; k < expected.size(); ++k) scale = std::max(scale, std::abs(expected[k].get<double>()));
    for (std::size_t k = 0; k < expected.size(); ++k)
      expectClose(actual(k), expected[k].get<double>(), scale, what + "[" + std::to_string(k) + "]");
  }

  void expectTensor(const SymTensor2& actual, const io::Json& expected, const std::string& what) {
    const Real scale = std::max({std::abs(expected[0][0].get<double>()), std::abs(expected[0][1].get<double>()),
                                 std::abs(expected[1][1].get<double>())});
    expectClose(actual.xx, expected[0][0].get<double>(), scale, what + ".xx");
    expectClose(actual.xy, expected[0][1].get<double>(), scale, what + ".xy");
    expectClose(actual.xy, expected[1][0].get<double>(), scale, what + ".yx");
    expectClose(actual.yy, expected[1][1].get<double>(), scale, what + ".yy");
  }

  io::Json ref;
  std::unique_ptr<StressControlledModel> model;
  std::vector<Real> y;
};

TEST_F(SixParticles, PairGeometryMatches) {
  const Evaluation& e = model->evaluate(y.data());
  const auto& pairs = ref.at("pairs");
  std::size_t interacting = 0;
  for (const PairGeometry& g : e.pairs) {
    if (g.reducedGap >= 0.5) continue;
    ++interacting;
    bool found = false;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (pairs[k].at("i").get<double>() != g.i || pairs[k].at("j").get<double>() != g.j) continue;
      found = true;
      EXPECT_EQ(g.image, static_cast<int>(pairs[k].at("image_shift").get<double>()));
      expectClose(g.r.x, pairs[k].at("r_ij")[0].get<double>(), 1, "r_x");
      expectClose(g.r.y, pairs[k].at("r_ij")[1].get<double>(), 1, "r_y");
      expectClose(g.gap, pairs[k].at("gap").get<double>(), 1, "gap");
      const GapFunctions f = model->terms().lubrication()->gapFunctions(g.reducedGap);
      expectClose(f.L1, pairs[k].at("L1").get<double>(), 1, "L1");
      expectClose(f.Llog, pairs[k].at("Llog").get<double>(), 1, "Llog");
    }
    EXPECT_TRUE(found) << g.i << "-" << g.j;
  }
  EXPECT_EQ(interacting, pairs.size());
}

TEST_F(SixParticles, ResistanceMatrixMatches) {
  model->evaluate(y.data());
  const Eigen::MatrixXd R = Eigen::MatrixXd(model->resistance().matrix());
  const auto& expected = ref.at("resistance_matrix");
  Real scale = 0;
  for (std::size_t r = 0; r < expected.size(); ++r)
    for (std::size_t c = 0; c < expected.size(); ++c) scale = std::max(scale, std::abs(expected[r][c].get<double>()));
  for (std::size_t r = 0; r < expected.size(); ++r)
    for (std::size_t c = 0; c < expected.size(); ++c)
      expectClose(R(r, c), expected[r][c].get<double>(), scale, "R(" + std::to_string(r) + "," + std::to_string(c) + ")");
}

TEST_F(SixParticles, ForcesAndVelocitiesMatch) {
  const Evaluation& e = model->evaluate(y.data());
  expectVector(e.strainForcing, ref.at("strain_force_unit_rate"), "R_FE:E");
  expectVector(e.directForce, ref.at("contact_force_torque"), "F_c");
  expectVector(e.velocityDirect, ref.at("velocity_rate_independent"), "V_c");
  expectVector(e.velocityUnitRate, ref.at("velocity_unit_rate"), "V_h");
  expectClose(e.shearRate, ref.at("shear_rate").get<double>(), 1, "gdot");
  expectVector(e.velocity, ref.at("velocity"), "V");
}

TEST_F(SixParticles, StressesMatch) {
  const Evaluation& e = model->evaluate(y.data());
  const StressBreakdown s = computeStress(model->view(), e);
  expectTensor(s.rateIndependent, ref.at("sigma_rate_independent"), "sigma_I");
  expectTensor(s.unitRate, ref.at("sigma_unit_rate"), "sigma_P");
  expectTensor(s.total, ref.at("stress"), "sigma");
  expectClose(s.pressure(), ref.at("pressure").get<double>(), 1, "P");
  // The per-particle stresses add up to the bulk stress minus the solvent.
  SymTensor2 sum;
  for (const auto& S : s.perParticle) sum += S;
  const SymTensor2 particles = s.total - s.solvent;
  expectClose(sum.xy, particles.xy, 1, "sum of per-particle xy");
  expectClose(sum.xx, particles.xx, 1, "sum of per-particle xx");
}

TEST_F(SixParticles, SpringRatesMatch) {
  const Evaluation& e = model->evaluate(y.data());
  const auto& rates = ref.at("spring_rates");
  const auto& pairs = model->pairList().pairs();
  ASSERT_EQ(rates.size(), 2u);
  for (std::size_t k = 0; k < rates.size(); ++k) {
    const PairIndex p{static_cast<int>(rates[k].at("i").get<double>()), static_cast<int>(rates[k].at("j").get<double>())};
    const std::size_t idx = std::find(pairs.begin(), pairs.end(), p) - pairs.begin();
    const Index slot = model->springSlots().slotOf()[idx];
    expectClose(e.rates(model->layout().spring(slot)), rates[k].at("spring_rate").get<double>(), 1, "spring rate");
  }
}

}  // namespace
}  // namespace shearjam
