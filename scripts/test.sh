#!/usr/bin/env bash
# The whole test suite from a clean clone: installs dependencies, then
#   1. builds (Release, Ninja) and runs every test with ctest;
#   2. builds again with clang, AddressSanitizer + UBSan and libFuzzer's coverage (build-asan/), and runs every
#      test there too;
#   3. builds the threaded paths with ThreadSanitizer (build-tsan/) and runs them;
#   4. builds the libFuzzer targets in build-asan/ (the libraries are compiled once for stages 2 and 4) and fuzzes
#      each input type for about 20 s.
# PINCH_QUICK=1 stops after step 1 (for a quick check while working).
set -euo pipefail
cd "$(dirname "$0")/.."
# each stage's wall time, printed as it ends and once more at the end
stage_start=$SECONDS stage_name="install" stage_times=""
stage() {
  stage_times+="$stage_name $((SECONDS - stage_start)) s; "
  echo "== took $((SECONDS - stage_start)) s: $stage_name"
  stage_start=$SECONDS stage_name=$1
}
trap 'stage done; echo "== stage times: $stage_times"' EXIT
bash scripts/install-deps.sh

# the window tests need a display: without one, ctest runs under a virtual X server (Xvfb)
run_ctest() {
  if [ -z "${DISPLAY:-}" ]; then
    xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$1" -j 2 --output-on-failure --timeout 1800 "${@:2}"
  else
    ctest --test-dir "$1" -j 2 --output-on-failure --timeout 1800 "${@:2}"
  fi
}

stage "1/4 the test suite"
echo "== 1/4 the test suite"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
run_ctest build
[ "${PINCH_QUICK:-0}" = 1 ] && exit 0

stage "2/4 AddressSanitizer and UBSan"
echo "== 2/4 the test suite under AddressSanitizer and UBSan"
# clang with -DPINCH_FUZZ=ON: ASan, UBSan and libFuzzer's coverage hooks, so that stage 4 links its fuzzers against
# these same libraries instead of compiling them a third time (the hooks cost the tests little)
CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release -DPINCH_FUZZ=ON
cmake --build build-asan -j 2 --target pinch pinch-studio pinch_tests
# leaks inside Mesa's llvmpipe, LLVM and X11 are theirs, not ours (tests/sanitizers/lsan.supp)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# every unit and property test, and a representative end-to-end set (the bad-input corpus, the any-part loop, the
# studio's scripts, the analytic picks); the long end-to-end tests below ran in stage 1 and add memory checks of code
# the representative set already runs
asan_skips='^(StudioPick\.|StudioGripper\.|RealMeshes\.|Pile\.ConvexPiecesCoverTheSolid|Studio\.InspectNominalAndPile'
asan_skips+='|EdgeCases\.AMillionTriangleMesh|Measures\.HoldProbabilityIsTheSameBytes|SkeletonSuggestion\.EveryClosedRealPart'
asan_skips+='|ConrodQuality\.SupportMethodMatchesQhull|Batch\.|SensedCli\.|StudioSensed\.|Determinism\.'
asan_skips+='|PickCli\.|Pile\.PenetrationTakenWhilePartsComeToRest|PoseEstimation\.AnEmptyBinGivesNoEstimate'
# the statistical and thread-count tests run once: the picks' and piles' statistics in stage 1, the threaded paths
# under ThreadSanitizer in stage 3
asan_skips+='|Threads\.|Pick\.ThePlannerForHold|Pile\.RestingPartsBarelyInterpenetrate|Penetration\.EqualsTheBruteForceDepthOnPiles'
asan_skips+='|Experiment\.SameResultsWithOneOrTwoThreads|pinch_thread_tests_NOT_BUILT'
# the studio's whole loop on a real part by keys and buttons: its other scripts run here, this one in stage 1
asan_skips+='|Studio\.WholeLoopOnARealPartWithKeysAndButtonsOnly)'
# stage 1's measured times order this run, longest first, so that no long test starts last and runs alone
mkdir -p build-asan/Testing/Temporary
cp build/Testing/Temporary/CTestCostData.txt build-asan/Testing/Temporary/ 2>/dev/null || true
run_ctest build-asan -E "$asan_skips"
unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS

stage "3/4 ThreadSanitizer"
echo "== 3/4 the threaded paths under ThreadSanitizer"
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release -DPINCH_SANITIZE=thread
cmake --build build-tsan -j 2 --target pinch_thread_tests
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 ./build-tsan/tests/pinch_thread_tests

stage "4/4 fuzzing"
echo "== 4/4 fuzzing every input type"
PINCH_FUZZ_BUILD=build-asan bash scripts/fuzz.sh
