// shearjam case --schema | --schema --markdown; shearjam generate.
#include <cstdio>

#include "shearjam/casefile/SchemaDocs.hpp"
#include "shearjam/cli/CaseCommand.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/io/ConfigurationFile.hpp"
#include "shearjam/run/CaseSchema.hpp"
#include "shearjam/run/CommandLine.hpp"
#include "shearjam/run/RunSetup.hpp"

namespace shearjam::app {

int caseCommand(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--schema", "--markdown"});
  const bool schema = std::find(cl.positional.begin(), cl.positional.end(), "--schema") != cl.positional.end();
  const bool markdown = std::find(cl.positional.begin(), cl.positional.end(), "--markdown") != cl.positional.end();
  if (cl.help || !schema) {
    std::fputs("usage: shearjam case --schema [--markdown]\nPrints every case-file key with its type, unit, default, range and help.\n",
               cl.help ? stdout : stderr);
    return cl.help ? 0 : 2;
  }
  const std::string text = markdown ? io::schemaMarkdown(caseSchema()) : io::schemaText(caseSchema());
  std::fputs(text.c_str(), stdout);
  return 0;
}

int generateCommand(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--set", "--out"});
  if (cl.help) {
    std::fputs("usage: shearjam generate [CASE.ini] [--set ...] --out FILE\n"
               "Writes the case's relaxed random initial configuration to FILE.\n", stdout);
    return 0;
  }
  if (!cl.out) throw InputError("generate: --out FILE is required");
  const io::Case c = loadCase(cl);
  RunSetup setup = setupFromCase(c);
  const InitialConfiguration init = makeInitialConfiguration(c, setup.scene, !cl.caseFile);
  for (const std::string& w : init.warnings) std::fprintf(stderr, "shearjam: warning: %s\n", w.c_str());
  io::ConfigurationData d;
  d.Lx = setup.scene.lx;
  d.Ly = setup.scene.ly;
  d.strain = init.strain;
  d.radius = setup.scene.radius;
  d.position = init.position;
  d.angle = init.angle;
  io::writeConfiguration(*cl.out, d);
  std::fprintf(stderr, "wrote %zu particles to %s (%s, smallest gap %.3g a, %ld relaxation steps)\n",
               d.radius.size(), cl.out->c_str(), init.state.c_str(), init.minGap, init.relaxationSteps);
  return 0;
}

}  // namespace shearjam::app
