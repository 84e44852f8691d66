"""Skips the Python tests cleanly where the module cannot load for a reason
that is not a defect: a sanitizer build (make sanitize), whose extension
needs the sanitizer runtime preloaded into the interpreter. ctest reports
the test as skipped on the line printed here (SKIP_REGULAR_EXPRESSION)."""
import sys

REASON = None
try:
    import valgus  # noqa: F401
except ImportError as error:
    if "__asan" in str(error) or "__ubsan" in str(error) or "__sanitizer" in str(error):
        REASON = "the module is a sanitizer build (%s)" % str(error).splitlines()[0]
    else:
        raise

collect_ignore_glob = ["test_*.py"] if REASON else []


def pytest_sessionfinish(session, exitstatus):
    if REASON:
        sys.stdout.write("\npython tests skipped: %s\n" % REASON)
        session.exitstatus = 0
