#!/usr/bin/env bash
# Golden tests: renders every scene of golden/scenes.txt with LINEWORK and
# compares SVG, PNG and JSON byte for byte with golden/ (determinism), once
# with each thread count of GOLDEN_THREADS (default "1 4": the output must
# not depend on it). On a mismatch it runs `linework diff` on the pair and
# prints what differs, the actual file and the diff picture.
#   tests/golden.sh LINEWORK            compare (exit 1 on any difference)
#   tests/golden.sh LINEWORK --update   regenerate golden/ (look at every picture before committing)
set -euo pipefail
lw=$(realpath "$1"); mode=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
read -r -a threads_list <<< "${GOLDEN_THREADS:-1 4}"
first=${threads_list[0]}
out=$(mktemp -d /tmp/linework-golden.XXXXXX)
fail=0

# report EXPECTED ACTUAL WHAT: the diff's summary, the files, the picture.
report() {
  local diffpng="$2.diff.png" status=0
  echo "FAIL $3"
  "$lw" diff "$1" "$2" --out "$diffpng" --verbose | sed 's/^/  /' || status=$?
  [ "$status" = 0 ] && echo "  (equal within tolerance, but not byte-identical)"
  echo "  expected: $1"
  echo "  actual:   $2"
  [ -e "$diffpng" ] && echo "  diff:     $diffpng"
  return 0
}

while IFS='|' read -r name args; do
  name=$(echo "$name" | xargs); [ -z "$name" ] || [ "${name:0:1}" = "#" ] && continue
  for threads in "${threads_list[@]}"; do
    dir="$out/t$threads"; mkdir -p "$dir"
    # shellcheck disable=SC2086
    "$lw" render $args --threads "$threads" -o "$dir/$name.svg" -o "$dir/$name.png" --json "$dir/$name.json"
  done
  for ext in svg png json; do
    actual="$out/t$first/$name.$ext"
    for threads in "${threads_list[@]:1}"; do
      if ! cmp -s "$actual" "$out/t$threads/$name.$ext"; then
        report "$actual" "$out/t$threads/$name.$ext" "$name.$ext differs between $first and $threads threads"; fail=1
      fi
    done
    if [ "$mode" = "--update" ]; then
      cp "$actual" "golden/$name.$ext"
    elif ! cmp -s "$actual" "golden/$name.$ext"; then
      report "golden/$name.$ext" "$actual" "$name.$ext differs from golden/$name.$ext"; fail=1
    fi
  done
done < golden/scenes.txt
[ "$mode" = "--update" ] && echo "golden/ regenerated from $out/t$first"
[ $fail = 0 ] && echo "golden: all scenes identical" && rm -rf "$out"
exit $fail
