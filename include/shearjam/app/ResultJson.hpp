#pragma once
// The JSON form of stage results and solver counters, shared by summary.json and checkpoints.
#include "shearjam/integrate/SolverCounters.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"

namespace shearjam::app {

io::JsonValue stageResultJson(const StageResult& r);
StageResult stageResultFromJson(const io::JsonValue& s);
io::JsonValue countersJson(const integrate::SolverCounters& c, long factorizations);
// The counters written by countersJson (its "factorizations" is read by the caller).
integrate::SolverCounters countersFromJson(const io::JsonValue& s);

}  // namespace shearjam::app
