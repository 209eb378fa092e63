#pragma once
#include <string>
#include <vector>

namespace leggo::app {
/// Run tools/report/report.py over run folders into `out`; an exit status.
int makeReport(const std::vector<std::string>& runs, const std::string& out);
}  // namespace leggo::app
