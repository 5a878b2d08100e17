#pragma once
// A shard's output resumed where it stopped (sweep --resume): a job that was killed, preempted
// or timed out and is run again by its scheduler continues from the designs its file holds.

#include <cstddef>
#include <string>

#include "armcap/model/sweep.hpp"
#include "armcap/sizing/sweep.hpp"
#include "armcap/sizing/sweep_run.hpp"

namespace armcap {

/// Where an output continues: the bytes of its whole lines, and the designs (positions of the
/// shard) they hold.
struct SweepResume {
  unsigned long long bytes = 0;
  std::size_t designs = 0;
  bool torn = false;  // a last line without its line break was there, to be redone
};

/// The resume point of `path` for `selection`'s shard: nothing where the file does not exist or
/// is empty. Reads the file's first line and its tail only (a 1 GB output is not read whole):
/// its last line, when it has no line break, is torn (dropped, to be redone); its first and last
/// whole lines must be the designs `sweep` gives at the shard's first position and at the one
/// the last line's index names (their `index` and `design`), else the file is another sweep's or
/// another shard's and this throws InputError naming it and the line. A file holding every
/// design of the shard resumes at its end.
SweepResume sweep_resume_point(const std::string& path, const SweepSelection& selection,
                               const SweepEvaluator& sweep, const SweepSpec& spec);

}  // namespace armcap
