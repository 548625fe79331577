#include "verify/context.h"
namespace delpsc {
CheckResult check_tbp(const VerifyContext& ctx) { CheckResult r; r.status = CheckStatus::NotApplicable; return r; }
}
