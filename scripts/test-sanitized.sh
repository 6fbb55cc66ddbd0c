#!/usr/bin/env bash
# The C++ and Python tests of the VTK build, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DVI_SANITIZE=ON) in build-sanitize/. Fails on
# any failed test and on any sanitizer report, also one in a test that
# passed anyway. Slow (every test runs a few times slower): not part of
# scripts/test-all.sh or CI.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VI_SANITIZE_BUILD_DIR="${VI_SANITIZE_BUILD_DIR:-$VI_SOURCE_DIR/build-sanitize}"

# shellcheck disable=SC2086
vi_install_packages $VI_VTK_PACKAGES
echo "== configure and build $VI_SANITIZE_BUILD_DIR"
cmake -S "$VI_SOURCE_DIR" -B "$VI_SANITIZE_BUILD_DIR" -DVI_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$VI_SANITIZE_BUILD_DIR" -j "$VI_JOBS"

# The first report stops the process (halt_on_error), so that a test cannot
# pass over it; the stack traces name the line.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The corrupted-input sweep's hang guard, scaled to the instrumented speed.
export VI_TIME_LIMIT_SCALE="${VI_TIME_LIMIT_SCALE:-20}"
log_dir="$VI_SANITIZE_BUILD_DIR/sanitizer-logs"
rm -rf "$log_dir"
mkdir -p "$log_dir"
status=0

echo "== C++ tests (ASan with leak detection, UBSan)"
# ctest, not the test executables directly: gtest_discover_tests' list of
# tests, labels and timeouts as in the ordinary build.
ASAN_OPTIONS="detect_leaks=1" \
  ctest --test-dir "$VI_SANITIZE_BUILD_DIR" -E '^Python\.' --output-on-failure -j "$VI_JOBS" || status=1
# LastTest.log holds every test's output, also that of the tests that passed.
cp "$VI_SANITIZE_BUILD_DIR/Testing/Temporary/LastTest.log" "$log_dir/cxx.log"

echo "== Python tests (ASan runtime preloaded into the interpreter)"
# The wrapped module is instrumented but python3 is not: the ASan runtime
# has to be loaded first, and the interpreter's deliberate leaks (interned
# objects, module state kept until exit) are not ours to report. libstdc++
# is preloaded too: python3 does not link it, and ASan resolves the real
# __cxa_throw behind its interceptor when it starts, so the first C++
# exception (CGAL's filtered predicates throw and catch one on purpose)
# would otherwise stop it with "CHECK failed ... real___cxa_throw".
LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libstdc++.so)" ASAN_OPTIONS="detect_leaks=0" \
  ctest --test-dir "$VI_SANITIZE_BUILD_DIR" -R '^Python\.' --output-on-failure || status=1
cp "$VI_SANITIZE_BUILD_DIR/Testing/Temporary/LastTest.log" "$log_dir/python.log"

pattern='ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error:'
reports="$(cat "$log_dir"/*.log | grep -cE "$pattern" || true)"
echo
echo "== $reports sanitizer report(s)"
if [ "$reports" -gt 0 ]; then
  grep -hE "$pattern" "$log_dir"/*.log | sort | uniq -c
  status=1
fi
exit "$status"
