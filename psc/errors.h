// Error types shared by every module. Each maps to one documented exit code
// of the `delpsc` command (see README): bad input 2, internal error 3.
#pragma once

#include <stdexcept>
#include <string>

namespace delpsc {

// The input breaks a rule of shared/psc-format.md (or is not readable).
// `rule` is a short stable id (e.g. "patch-boundary-on-curve"), `element` the
// element name ("patch:4") or the file, and what() the full sentence a person
// can act on.
class InputError : public std::runtime_error {
 public:
  InputError(std::string rule, std::string element, const std::string& message)
      : std::runtime_error(message), rule_(std::move(rule)), element_(std::move(element)) {}
  const std::string& rule() const { return rule_; }
  const std::string& element() const { return element_; }

 private:
  std::string rule_;
  std::string element_;
};

// Documented exit codes of every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,  // a check failed, or a run did not converge
  kExitBadInput = 2,     // bad input or usage
  kExitInternal = 3,     // internal error (a bug: please report it)
  kExitUndecided = 4,    // no check failed, but one could not decide (never a pass)
};

}  // namespace delpsc
