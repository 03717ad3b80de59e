#!/usr/bin/env bash
# Fuzzes every file format littoral reads (fuzz/, docs/reliability.md, "Fuzzing"): builds the
# libFuzzer targets (clang, ASan + UBSan, build/fuzz), replays the regression inputs of
# fuzz/regressions/<target>/, then runs each target for SECONDS (default 60) from a corpus seeded
# with the bundled files, two targets at a time, and prints each one's executions and coverage
# (also in build/fuzz/report.csv). A crash, a sanitizer report, a leak, a hang (10 s) or an
# exception other than InputError fails the run and keeps the input as
# build/fuzz/findings/<target>-crash-… (add it to fuzz/regressions/<target>/ and a unit test once
# fixed). The corpora in build/fuzz/corpus/ grow from run to run.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   targets: scene legend materials atmosphere hull manifest fly_script
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene legend materials atmosphere hull manifest fly_script)

scripts/setup.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target fuzzers
build=build/fuzz
mkdir -p "$build/corpus" "$build/findings" "$build/logs"

# Seeds: the bundled files of each format, and fuzz/seeds/<target>/.
seeds() {
  case "$1" in
    scene) ls data/demo/*.toml tests/scene/scenes/*.toml ;;
    legend) ls data/legends/*.csv data/*/*legend*.csv ;;
    materials) ls data/materials/materials.csv ;;
    atmosphere) ls tests/scene/scenes/*atmosphere*.csv ;;
    hull) ls data/demo/*.obj ;;
    manifest) find tests data -name manifest.json ;;
    fly_script) true ;;
  esac
  [ -d "fuzz/seeds/$1" ] && find "fuzz/seeds/$1" -type f
  true
}

# The scene file's keys (docs/scene-file.md) and TOML's punctuation as a dictionary.
grep -o '^| `[^`]*`' docs/scene-file.md | tr -d '|` ' | tr '.' '\n' | tr -d '[]' | sort -u |
  sed '/^$/d; s/.*/"&"/' > "$build/scene.dict"
printf '"["\n"[["\n"]]"\n" = "\n"{"\n"}"\n"true"\n"false"\n"1e9"\n"-1"\n"nan"\n"inf"\n' >> "$build/scene.dict"

run_target() {
  local target=$1 binary="$build/fuzz/fuzz_$1" corpus="$build/corpus/$1" log="$build/logs/$1.log"
  local options=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/findings/$target-")
  [ "$target" = scene ] && options+=(-dict="$build/scene.dict")
  mkdir -p "$corpus"
  if [ -d "fuzz/regressions/$target" ] && [ -n "$(ls -A "fuzz/regressions/$target")" ]; then
    "$binary" "${options[@]}" "fuzz/regressions/$target"/* >"$build/logs/$target-regressions.log" 2>&1 ||
      { echo "$target: a regression input fails again ($build/logs/$target-regressions.log)"; return 1; }
  fi
  mapfile -t seed_files < <(seeds "$target")
  local seed_dir="$build/seeds/$target"
  rm -rf "$seed_dir" && mkdir -p "$seed_dir"
  [ ${#seed_files[@]} -eq 0 ] || cp "${seed_files[@]}" "$seed_dir/"
  if "$binary" "${options[@]}" -max_total_time="$seconds" "$corpus" "$seed_dir" >"$log" 2>&1; then
    echo "$target: ok"
  else
    echo "$target: FINDING, see $log and $build/findings/"
    return 1
  fi
}
export -f run_target seeds
export build seconds

printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_target {}' && status=0 || status=$?

echo "target,seconds,executions,executions_per_s,coverage_edges,features,corpus_inputs" > "$build/report.csv"
printf '%-12s %12s %10s %8s %8s %7s\n' target executions exec/s edges features corpus
for target in "${targets[@]}"; do
  log="$build/logs/$target.log"
  [ -f "$log" ] || continue
  runs=$(grep -oE 'stat::number_of_executed_units: +[0-9]+' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -oE 'stat::average_exec_per_sec: +[0-9]+' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo 0)
  corpus=$(find "$build/corpus/$target" -type f | wc -l)
  echo "$target,$seconds,$runs,$rate,$cov,$ft,$corpus" >> "$build/report.csv"
  printf '%-12s %12s %10s %8s %8s %7s\n' "$target" "$runs" "$rate" "$cov" "$ft" "$corpus"
done
exit "$status"
