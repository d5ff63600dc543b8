#pragma once
// The JSON form of stage results and solver counters, shared by summary.json and checkpoints.
#include "shearjam/integrate/SolverCounters.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {

io::Json stageResultJson(const StageResult& r);
// nlohmann's exceptions for a missing member or one of the wrong type (see io::readJsonFields).
StageResult stageResultFromJson(const io::Json& s);
io::Json countersJson(const integrate::SolverCounters& c, long factorizations);
// The counters written by countersJson (its "factorizations" is read by the caller).
integrate::SolverCounters countersFromJson(const io::Json& s);
// A stage's work (StageResult::work); its "factorizations" are those of R only.
io::Json stageWorkJson(const StageWork& w);
StageWork stageWorkFromJson(const io::Json& s);

}  // namespace shearjam::app
