#pragma once
// The JSON form of stage results and solver counters, shared by summary.json and checkpoints.
#include "shearjam/integrate/SolverCounters.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/protocol/ShearProtocol.hpp"
#include "shearjam/protocol/ZminSampler.hpp"

namespace shearjam::app {

// "end" and "jammed" / "at_rest" say the stage's outcome (protocol/StageOutcome.hpp); the
// protocol's every-step minimum of Z is "Z_min_every_step".
io::Json stageResultJson(const StageResult& r);
// "Z_min" (over samples at a fixed strain interval, ZminSampler.hpp), "Z_min_strain_interval" and
// "Z_min_samples".
void addZminSamples(io::Json& stage, const ZminStage& z, Real interval);
// nlohmann's exceptions for a missing member or one of the wrong type (see io::readJsonFields).
StageResult stageResultFromJson(const io::Json& s);
io::Json countersJson(const integrate::SolverCounters& c, long factorizations);
// The counters written by countersJson (its "factorizations" is read by the caller).
integrate::SolverCounters countersFromJson(const io::Json& s);
// A stage's work (StageResult::work); its "factorizations" are those of R only.
io::Json stageWorkJson(const StageWork& w);
StageWork stageWorkFromJson(const io::Json& s);

}  // namespace shearjam::app
