# Checks of a directory of rendered frames, sourced by the binary's shell tests (batch_runs_test.sh,
# stream_faults_test.sh); each calls the sourcing script's fail().

# The case passed: its frames (tens of MB a case) are removed unless LITTORAL_KEEP_TEST_OUTPUT is
# set, so that a suite run twice over (plain and sanitized, as CI does) fits a small disk; a
# failing case keeps them for a look.
passed() {
  echo "ok: $case"
  [ -n "${LITTORAL_KEEP_TEST_OUTPUT:-}" ] || { cd / && rm -rf "$work"; }
}

# Every file of directory $1 is in $2 with the same bytes, and $2 has no other file.
same_files() {
  local a=$1 b=$2 name
  diff <(ls -A "$a") <(ls -A "$b") >&2 || fail "$a and $b hold different files"
  for name in $(ls -A "$a"); do cmp -s "$a/$name" "$b/$name" || fail "$name differs between $a and $b"; done
}

no_temporaries() {
  if ls -A "$1" | grep -q '^\.partial-'; then fail "temporaries left in $1: $(ls -A "$1" | grep '^\.partial-')"; fi
}

# Each frame with a sidecar in $1 has all ten files of the bundled flight (two sensors, five files
# each for the ladar, four for the camera, plus nothing else).
frames_complete() {
  local dir=$1 k
  for json in "$dir"/ladar_*.json; do
    [ -e "$json" ] || continue
    k=$(basename "$json" .json); k=${k#ladar_}
    [ "$(ls "$dir" | grep -c "_${k}")" -eq 10 ] || fail "frame $k in $dir is not complete: $(ls "$dir" | grep "_${k}")"
  done
}
