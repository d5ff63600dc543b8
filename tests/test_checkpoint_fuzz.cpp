// Random damage to a real checkpoint, resumed in this process: every mutant (a bit flipped, bytes
// replaced, inserted, deleted or duplicated, a digit changed, the text cut) must be refused as bad
// input (InputError: exit status 2 from the command line) or resume to exactly the result of the
// run that never stopped. A mutant that resumes to anything else is a silent difference and fails
// the test; so does any other exception. The mutations are seeded and each failure prints its
// mutant's number. SHEARJAM_CHECKPOINT_MUTANTS sets how many (default 300, which runs in a few
// seconds; scripts/fuzz-checkpoint.sh runs 10^4) and SHEARJAM_CHECKPOINT_SEED the seed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <random>

#include "CliHarness.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/run/RunCommand.hpp"

namespace shearjam {
namespace {

using namespace shearjam::testing;

long fromEnvironment(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

// Never the same text: each kind of edit changes at least one byte.
std::string mutate(std::string text, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  const std::string original = text;
  while (text == original) {
    const std::size_t at = pick(text.size());
    switch (rng() % 7) {
      case 0:
      case 1:  // one bit flipped (the most common damage of a disk or a copy)
        text[at] = static_cast<char>(text[at] ^ (1 << pick(8)));
        break;
      case 2:  // a byte replaced by one that matters to JSON
        text[at] = "0123456789.-+eE,:[]{}\" tfn"[pick(26)];
        break;
      case 3:  // a byte inserted
        text.insert(at, 1, "0123456789.-e,\" "[pick(16)]);
        break;
      case 4:  // a run deleted
        text.erase(at, 1 + pick(8));
        break;
      case 5: {  // a run duplicated
        const std::string run = text.substr(at, 1 + pick(30));
        text.insert(pick(text.size() + 1), run);
        break;
      }
      default: {  // a digit changed to another
        const std::size_t d = text.find_first_of("0123456789", at);
        if (d != std::string::npos) text[d] = static_cast<char>('0' + (text[d] - '0' + 1 + pick(9)) % 10);
        break;
      }
    }
  }
  return text;
}

std::map<std::string, std::string> resultFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && name != "checkpoint.json" && name != "run.json") files[name] = readFile(e.path());
  }
  io::Json summary = io::parseJson(files.at("summary.json"));
  summary.erase("wall_seconds");
  summary.erase("peak_rss_mb");
  files["summary.json"] = summary.dump();
  return files;
}

TEST_F(Cli, CheckpointMutantsAreRefusedOrResumeToTheSameResult) {
  const std::string run = "run --quiet --set system.particles=16 --set system.area_fraction=0.76 "
                          "--set output.checkpoint_steps=100 --set output.snapshot_strain=0.005 ";
  ASSERT_EQ(shearjam(run + "--out whole").status, 0);
  ASSERT_EQ(shearjam(run + "--raise-after-steps 250:KILL --out killed").status, 137);
  const fs::path dir = path("killed");
  const std::string pristine = readFile(dir / "checkpoint.json");
  const std::map<std::string, std::string> whole = resultFiles(path("whole"));
  fs::copy(dir, path("pristine"), fs::copy_options::recursive);

  const long mutants = fromEnvironment("SHEARJAM_CHECKPOINT_MUTANTS", 300);
  std::mt19937_64 rng(static_cast<unsigned long long>(fromEnvironment("SHEARJAM_CHECKPOINT_SEED", 21)));
  long refused = 0, identical = 0, different = 0;
  for (long m = 0; m < mutants; ++m) {
    const std::string mutant = mutate(pristine, rng);
    writeFile(dir / "checkpoint.json", mutant);
    try {
      const int status = app::runCommand({"--resume", dir.string(), "--quiet"});
      if (status == 0 && resultFiles(dir) == whole) {
        ++identical;
      } else {
        ++different;
        ADD_FAILURE() << "mutant " << m << " resumed (status " << status << ") to another result:\n" << mutant;
      }
      fs::remove_all(dir);
      fs::copy(path("pristine"), dir, fs::copy_options::recursive);
    } catch (const InputError&) {
      ++refused;
      EXPECT_FALSE(fs::exists(dir / "summary.json")) << "mutant " << m << " was refused after work";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << m << ": not an InputError: " << e.what() << "\n" << mutant;
    }
  }
  std::printf("checkpoint mutants: %ld, refused %ld, resumed to the identical result %ld, resumed to another %ld\n",
              mutants, refused, identical, different);
  EXPECT_EQ(refused + identical, mutants);
  EXPECT_EQ(different, 0);
}

}  // namespace
}  // namespace shearjam
