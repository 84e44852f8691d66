# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: how the sanitizers
# report. Any report fails the run (halt_on_error, UBSan's
# -fno-sanitize-recover); third-party leaks are suppressed by name, never by
# turning LeakSanitizer off.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan-suppressions.txt:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
