#include "reports/build_info.hpp"

#ifndef PDR_GIT_REVISION
#define PDR_GIT_REVISION ""
#endif

namespace pdr::reports {

std::string build_git_revision() { return PDR_GIT_REVISION; }

}  // namespace pdr::reports
