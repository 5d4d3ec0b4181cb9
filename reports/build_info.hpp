#pragma once
// Facts about this build for the provenance of results.json.
#include <string>

namespace pdr::reports {

/// Short git revision of the source tree when the build was configured; empty when unknown.
std::string build_git_revision();

}  // namespace pdr::reports
