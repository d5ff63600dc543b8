#pragma once
// One run per output folder: `shearjam run --out DIR` refuses a folder that holds a run (so that
// two runs' files never mix and `analyse` never counts a stale snapshot) unless --overwrite, which
// removes the old run's files, and only those, once the new run's input is accepted.
#include <filesystem>
#include <string>
#include <vector>

namespace shearjam::app {

// The files and folders of a run that `dir` holds (run.json, checkpoint.json, snapshots/, ...,
// and temporaries of atomic writes), by name; empty when it holds none.
std::vector<std::string> runFilesIn(const std::filesystem::path& dir);

// InputError saying what is there and how to go on, when `dir` holds a run: its run.json, which a
// run writes last of its first files (RunCommand.cpp). Files of a start cut short before it are
// no run: they are cleared and the run starts afresh.
void refuseFolderWithARun(const std::filesystem::path& dir);

// Removes the temporaries of atomic writes cut short (in `dir` and `dir`/snapshots). Only for the
// holder of the folder's lock (RunFolderLock), so that no write of a living process is removed.
void removeStaleTemporaries(const std::filesystem::path& dir);

// Removes what runFilesIn lists (other files of the folder are left alone).
void clearRunFiles(const std::filesystem::path& dir);

}  // namespace shearjam::app
