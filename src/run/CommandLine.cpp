#include "shearjam/run/CommandLine.hpp"

#include <algorithm>

#include "shearjam/casefile/CaseParser.hpp"
#include "shearjam/core/Errors.hpp"
#include "shearjam/run/CaseSchema.hpp"

namespace shearjam::app {

CommandLine parseCommandLine(const std::vector<std::string>& args, const std::vector<std::string>& allowed) {
  CommandLine cl;
  auto takesValue = [&](std::size_t& k, const std::string& flag) {
    if (k + 1 >= args.size()) throw InputError(flag + " needs a value");
    return args[++k];
  };
  // A second --out or --resume is a mistake (which one was meant?), not "the last one wins".
  auto once = [](std::optional<std::string>& slot, const std::string& flag, std::string value) {
    if (slot) throw InputError(flag + " given twice ('" + *slot + "' and '" + value + "')");
    slot = std::move(value);
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a.rfind("--", 0) == 0 || a == "-h") {
      const std::string flag = a == "-h" ? "--help" : a;
      if (flag != "--help" && std::find(allowed.begin(), allowed.end(), flag) == allowed.end())
        throw InputError("unknown option " + a);
      if (flag == "--help") cl.help = true;
      else if (flag == "--quiet") cl.quiet = true;
      else if (flag == "--set") cl.overrides.push_back(takesValue(k, flag));
      else if (flag == "--overwrite") cl.overwrite = true;
      else if (flag == "--out") once(cl.out, flag, takesValue(k, flag));
      else if (flag == "--resume") once(cl.resume, flag, takesValue(k, flag));
      else if (flag == "--raise-after-steps") once(cl.raiseAfterSteps, flag, takesValue(k, flag));
      else cl.positional.push_back(flag);  // a flag the command interprets itself (e.g. --schema)
    } else if (!cl.caseFile && a.size() > 4 && a.substr(a.size() - 4) == ".ini") {
      cl.caseFile = a;
    } else {
      cl.positional.push_back(a);
    }
  }
  return cl;
}

io::Case loadCase(const CommandLine& cl) {
  if (cl.caseFile) return io::parseCaseFile(*cl.caseFile, caseSchema(), cl.overrides);
  return io::parseCaseText(kDefaultCase, "default case", caseSchema(), cl.overrides);
}

}  // namespace shearjam::app
