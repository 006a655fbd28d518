// eomc modes --sweep: runs analysis/sweep and writes DIR/sweep.csv (point, the swept values,
// f1..fK in Hz) and DIR/sweep.svg (f1..fK against the first swept parameter), only after every
// point succeeded; rank 0 writes under MPI. Returns the exit code.
#pragma once

#include <ostream>
#include <string>

#include "analysis/sweep.hpp"

namespace eomc {

int sweep_command(const SweepRequest& req, const std::string& output_dir, std::ostream& out, std::ostream& err);

}  // namespace eomc
