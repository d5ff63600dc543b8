// Fuzz tests of the readers of user input and of files read back: 10^4 mutated case files,
// configuration files and checkpoints each. Every one must be accepted or refused as bad input
// (InputError, which main turns into exit status 2); anything else (another exception, a crash,
// a sanitizer report in CI) fails the test. The mutations are seeded: a failure is reproducible,
// and its input is printed.
#include <gtest/gtest.h>

#include <random>

#include "CliHarness.hpp"
#include "UserDefaults.hpp"
#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/dynamics/StressControlledModel.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/Checkpoint.hpp"
#include "shearjam/run/ConfigurationCheck.hpp"
#include "shearjam/run/RunSetup.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

constexpr int kMutants = 10000;

// Bytes that matter to the readers, and a few that should not appear at all.
const std::string kAlphabet = std::string("[]=#;:.,-+eE0123456789 \t\n\r\"{}nulltrufas") + '\0' + "\xff\x80";

std::string mutate(std::string text, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = pick(text.size() + 1);
    switch (rng() % 7) {
      case 0:  // replace a byte
        if (at < text.size()) text[at] = kAlphabet[pick(kAlphabet.size())];
        break;
      case 1:  // insert a byte
        text.insert(at, 1, kAlphabet[pick(kAlphabet.size())]);
        break;
      case 2:  // delete a run
        text.erase(at, 1 + pick(12));
        break;
      case 3: {  // duplicate a run
        const std::string run = text.substr(at, 1 + pick(40));
        text.insert(pick(text.size() + 1), run);
        break;
      }
      case 4:  // truncate
        text.resize(at);
        break;
      case 5: {  // a number made extreme
        static const char* extremes[] = {"1e308", "-1e308", "1e-320", "0", "-0", "9223372036854775808", "inf", "nan", "-1"};
        text.insert(at, extremes[pick(9)]);
        break;
      }
      default: {  // a digit changed, where numbers are
        const std::size_t d = text.find_first_of("0123456789", at);
        if (d != std::string::npos) text[d] = static_cast<char>('0' + pick(10));
      }
    }
  }
  return text;
}

// Runs `read` on kMutants mutants of the seeds; only InputError may escape.
template <class Read>
void fuzz(const std::vector<std::string>& seeds, std::uint64_t seed, Read&& read) {
  std::mt19937_64 rng(seed);
  int accepted = 0, refused = 0;
  for (int k = 0; k < kMutants; ++k) {
    const std::string text = mutate(seeds[k % seeds.size()], rng);
    try {
      read(text);
      ++accepted;
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "mutant " << k << " threw " << typeid(e).name() << ": " << e.what() << "\n--- input ---\n" << text;
    }
  }
  // Both outcomes occur, or the mutations test nothing.
  EXPECT_GT(accepted, kMutants / 50);
  EXPECT_GT(refused, kMutants / 50);
}

TEST(Fuzz, CaseParserAcceptsOrRefusesEveryMutant) {
  std::vector<std::string> seeds{app::kDefaultCase};
  for (const char* name : {"reversal_phi077.ini", "sweep_friction_phi080.ini", "frictionless.ini"})
    seeds.push_back(readFile(sourceDir() / "cases" / name));
  seeds.push_back("[system]\nparticles = 16\nskin = 0.3\n[effects]\nfriction = 0.5\n[friction]\nrelaxation_time = 1e-3\n"
                  "[protocol]\nstage = 1\nstage = -0.5\nmax_strain = 0.1\n[integrator]\nrtol = 1e-5\n[output]\n"
                  "checkpoint_steps = 10\n");
  fuzz(seeds, 1, [](const std::string& text) {
    const io::Case c = io::parseCaseText(text, "fuzz.ini", app::caseSchema());
    app::setupFromCase(c);
    // What is recorded in run.json must read back to the same case.
    EXPECT_TRUE(io::parseCaseText(c.toIni(), "run.json", app::caseSchema()).sameValues(c));
  });
}

TEST(Fuzz, ConfigurationReaderAcceptsOrRefusesEveryMutant) {
  io::ConfigurationData d;
  d.Lx = d.Ly = 16;
  for (int i = 0; i < 9; ++i) {
    d.radius.push_back(i % 3 ? 1.0 : 1.4);
    d.position.push_back({2.7 + 5.3 * (i % 3), 2.7 + 5.3 * (i / 3)});
    d.angle.push_back(0.1 * i);
  }
  fuzz({io::formatConfiguration(d)}, 2, [](const std::string& text) {
    const io::ConfigurationData c = io::parseConfiguration(text, "fuzz.conf");
    app::checkConfiguration(c.position, c.radius, c.Lx, c.Ly, c.strain, [](int i) { return std::to_string(i); });
    // What a run then sets up before its first step (a huge box once overflowed the cell count).
    Scene scene;
    scene.lx = c.Lx;
    scene.ly = c.Ly;
    scene.radius = c.radius;
    scene = testing::withUserEffects(scene, {"effects.friction=off"});
    StressControlledModel model(scene);
    model.makeState(c.position, c.angle, c.strain);
  });
}

TEST(Fuzz, CheckpointReaderAcceptsOrRefusesEveryMutant) {
  app::Checkpoint k;
  for (int i = 0; i < 4; ++i) k.position.state.insert(k.position.state.end(), {1.0 + 4 * i, 2.0, 0.5});
  k.position.state.push_back(0.01);
  k.position.stage = 1;
  k.springs = {{{0, 1}, 1e-3, SpringMode::Stick}, {{2, 3}, -2e-3, SpringMode::Slide}};
  k.finished = {StageResult{}};
  k.zmin.finished = {{2.5, 3}};
  k.zmin.stage = 1;
  k.zmin.running = {3.0, 2};
  k.zmin.nextMultiple = 4;
  k.runHash = "fnv1a64:0123456789abcdef";
  const std::string text = app::checkpointJson(k).dump();
  fuzz({text, app::checkpointJson(k).dump(1)}, 3, [&](const std::string& mutant) {
    const app::Checkpoint back = app::checkpointFromJson(io::parseJson(mutant, "checkpoint.json"), "checkpoint.json");
    app::checkCheckpointFits(back, "checkpoint.json", k.runHash, 3, 4);
  });
}

}  // namespace
}  // namespace shearjam
