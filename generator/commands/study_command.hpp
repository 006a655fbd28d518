// eomc simulate --samples / --sweep: runs analysis/study and writes DIR/samples.csv (point,
// parameters, statistics), DIR/summary.csv (per statistic: mean, std, min, p5, p50, p95, max)
// and DIR/histogram.svg, only when every point succeeded (rank 0 under MPI). Returns the exit code.
#pragma once

#include <ostream>
#include <string>

#include "analysis/study.hpp"

namespace eomc {

int study_command(const StudyRequest& req, const std::string& output_dir, std::ostream& out, std::ostream& err);

}  // namespace eomc
