// The sanitizers' defaults for every program of a sanitizer build (CMakeLists.txt adds this file
// to each), so a test, the binary it runs and a fuzz target all check the same way without any
// environment: stop at the first report, with a stack, leaks included.
extern "C" {

const char* __asan_default_options() { return "detect_leaks=1:abort_on_error=0:strict_string_checks=1"; }
const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Quiet about the suppressions it used: a program's stderr is part of what the tests check.
const char* __lsan_default_options() { return "print_suppressions=0"; }

// Caches that third-party libraries keep until the process ends, which LeakSanitizer reports as
// leaks: fontconfig's font lists (cairo's text loads them) and cairo's own.
const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\nleak:libcairo.so\n"; }
}
