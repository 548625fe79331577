# Sourced by scripts/test.sh --sanitize and scripts/fuzz-readers.sh: every
# sanitizer report ends the process with a failure (children inherit these).
# With DELPSC_SANITIZER_REPORTS=DIR every report also goes to a file in DIR
# (pid-named), so one in a child whose failure a test expects (exit 1 or 2
# of a refused input) is still seen: scripts/test.sh fails on any file there.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
log=""
if [ -n "${DELPSC_SANITIZER_REPORTS:-}" ]; then mkdir -p "$DELPSC_SANITIZER_REPORTS"; log=":log_path=$DELPSC_SANITIZER_REPORTS/report"; fi
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1$log:${DELPSC_ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$here/ubsan.supp$log"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
if [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer; fi
