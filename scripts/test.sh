#!/usr/bin/env bash
# Installs what is missing, checks the format, builds (Release, build/) and runs every test.
#   scripts/test.sh             the test suite
#   scripts/test.sh --sanitize  the same suite built with ASan+UBSan in build-sanitize/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
# unformatted code fails before anything is built (scripts/format.sh formats it)
"$root/scripts/format.sh" --check

build=$root/build
extra=()
exclude=()
if [ "${1:-}" = "--sanitize" ]; then
  build=$root/build-sanitize
  extra=(-DPLAYFUL_SANITIZE=ON -DPLAYFUL_BUILD_BENCHMARKS=OFF)
  # leaks inside the system's Mesa only (see the file); every other report fails the test
  export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # Mesa's EGL driver is unloaded before LeakSanitizer reports, so its leaks have no module name
  # to suppress: the EGL renderer tests run in the normal suite only
  exclude=(-E 'EglBackend|OsmesaAndEglRenderers')
fi
"$root/scripts/build.sh" "$build" "${extra[@]}"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 600 "${exclude[@]}"
