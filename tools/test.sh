#!/usr/bin/env bash
# Sets up, builds and runs every test: the Release suite, the suite again under AddressSanitizer
# and UndefinedBehaviorSanitizer, the threaded suites (queue, batch evaluator, auto-encoder
# training, QD loop) under ThreadSanitizer, and a short fuzzing run of every input reader.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so clones in other folders share cached objects
export CCACHE_BASEDIR="$PWD"
# the sanitizer builds carry debug info, whose compile folder ccache would otherwise hash: without
# this, every clone recompiles them (measured: the ASan build took 650 s on a warm cache)
export CCACHE_NOHASHDIR=1
jobs=$(nproc)
start=$SECONDS
stage() { echo "== $1 ($((SECONDS - start)) s so far)"; }

tools/setup.sh

stage "tests (Release)"
ctest --test-dir build --output-on-failure -j"$jobs"

# the minimal build: no MPI, no rendering, no DART (docs/builds.md); ruda still builds, its
# suites pass, and the commands that need a missing part refuse with the option to build it
# (the explorer's browser test runs here too: its pages without videos). ccache gives it the
# Release build's objects; the kill campaigns, the soak, the Slurm array and the Python module's
# tests are left to the Release stage (they exercise no optional part that is left out here)
stage "tests (minimal build: -DRUDA_MPI=OFF -DRUDA_RENDER=OFF -DRUDA_DART=OFF)"
cmake -S . -B build-minimal -DRUDA_MPI=OFF -DRUDA_RENDER=OFF -DRUDA_DART=OFF >/dev/null
cmake --build build-minimal -j"$jobs"
ctest --test-dir build-minimal --output-on-failure -j"$jobs" \
  -E 'cli.run_fault_injection|cli.run_killed_and_resumed|cli.soak|cli.slurm_sweep|python\.'

# the MPI fault tests (killed and stopped ranks, 100 s under ASan), the kill campaigns (one run
# killed and resumed, the fault injection), the MPI sweep and the soak check process behaviour
# (exit codes, files left, throughput and memory over minutes), which the Release stage covers;
# the code paths they take run under the sanitizers in the other tests (a resumed run:
# ExperimentTest; MPI: cli.mpi_equal; a sweep: cli.sweep_and_analyze), and LSan checks leaks
# where the soak would only see RSS. Likewise the QD loop on DART (every variant, killed and
# resumed) and ruda reproduce's grid: their C++ runs under the sanitizers in dart_tests,
# ClaimsTest and the sweep test; the Slurm array (its scripts: SlurmArrayTest) and the
# explorer in a browser (its pages' C++: explore_tests and the cli.explore_* refusals). The
# Python module is not built here (an instrumented module cannot load into python3). `ruda bench
# --encoder`'s JSON test spends a minute here timing products (the training with a profile runs
# under the sanitizers in ConvAutoEncoderTest), and tools/run_against_bench.sh only times what
# other tests run
stage "tests (AddressSanitizer + UndefinedBehaviorSanitizer)"
# -O1 -g1: sanitizer builds compile in about half the time of -O2 -g and still give line numbers;
# without -DNDEBUG, so Eigen's and our assertions are checked too
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DRUDA_SANITIZE=address,undefined >/dev/null
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" \
  -E 'cli.mpi_faults|cli.run_fault_injection|cli.run_killed_and_resumed|cli.mpi_sweep|cli.soak|cli.run_dart_|cli.reproduce_small_grid|cli.slurm_sweep|cli.explorer_browser|cli.bench_encoder_json|cli.run_against_bench'

# gcc's libgomp is invisible to ThreadSanitizer; clang with LLVM's libomp and its Archer tool
# tells TSan about OpenMP's synchronisation
stage "threaded tests (ThreadSanitizer, clang + libomp + Archer)"
CC=clang CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DRUDA_SANITIZE=thread >/dev/null
cmake --build build-tsan -j"$jobs" --target engine_tests qd_tests
archer=$(ls /usr/lib/llvm-*/lib/libarcher.so | head -n 1)
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ignore_noninstrumented_modules=1 suppressions=$PWD/tests/tsan.supp" \
  OMP_TOOL_LIBRARIES="$archer" \
  ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R 'ResultQueue|BatchEvaluator|ConvAutoEncoder|QdLoop'
# the AVX-512 build (docs/builds.md), where this CPU has AVX-512: the auto-encoder's products
# take Eigen's 16-wide kernels there, so the suites that hold it to its contracts (the products
# bit-identical to Eigen's, training and the QD loop identical on any thread count) run on them
if grep -qw avx512f /proc/cpuinfo; then
  stage "auto-encoder and QD core tests (AVX-512 build: -DRUDA_ARCH=x86-64-v4 -DRUDA_AVX512=ON)"
  cmake -S . -B build-avx512 -DCMAKE_BUILD_TYPE=Release -DRUDA_ARCH=x86-64-v4 -DRUDA_AVX512=ON \
    >/dev/null
  cmake --build build-avx512 -j"$jobs" --target qd_tests
  ctest --test-dir build-avx512 --output-on-failure -j"$jobs" \
    -R 'ConvAutoEncoder|NnLayers|QdLoop|DescriptorSource|Archive|Relevance'
else
  stage "AVX-512 build left out: this CPU has no AVX-512"
fi
# every reader of outside input under libFuzzer, clang with ASan + UBSan, 20 s each (tools/fuzz.sh)
stage "fuzzing (libFuzzer, clang + ASan + UBSan)"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DRUDA_SANITIZE=address,undefined -DRUDA_FUZZ=ON \
  -DRUDA_DART=OFF >/dev/null
cmake --build build-fuzz -j"$jobs" --target fuzz_config fuzz_genome_file fuzz_npy fuzz_checkpoint \
  fuzz_run_folder fuzz_mjcf fuzz_csv
tools/fuzz.sh build-fuzz "${RUDA_FUZZ_SECONDS:-20}"
stage "done"
