// The version of this build: the project's version and `git describe` at
// configure time (what reports and certificates record).
#pragma once

namespace delpsc {

const char* delpsc_version();

}  // namespace delpsc
