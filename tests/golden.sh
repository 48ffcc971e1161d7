#!/usr/bin/env bash
# Golden tests: renders every scene of golden/scenes.txt with LINEWORK and
# compares SVG, PNG and JSON byte for byte with golden/, once with one
# thread and once with four (the output must not depend on it).
#   tests/golden.sh LINEWORK            compare (exit 1 on any difference)
#   tests/golden.sh LINEWORK --update   regenerate golden/ (look at every picture before committing)
set -euo pipefail
lw=$(realpath "$1"); mode=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
out=$(mktemp -d /tmp/linework-golden.XXXXXX)
fail=0
while IFS='|' read -r name args; do
  name=$(echo "$name" | xargs); [ -z "$name" ] || [ "${name:0:1}" = "#" ] && continue
  for threads in 1 4; do
    dir="$out/t$threads"; mkdir -p "$dir"
    # shellcheck disable=SC2086
    "$lw" render $args --threads "$threads" -o "$dir/$name.svg" -o "$dir/$name.png" --json "$dir/$name.json"
  done
  for ext in svg png json; do
    if ! cmp -s "$out/t1/$name.$ext" "$out/t4/$name.$ext"; then
      echo "FAIL $name.$ext differs between 1 and 4 threads: $out/t1/$name.$ext $out/t4/$name.$ext"; fail=1
    fi
    if [ "$mode" = "--update" ]; then
      cp "$out/t1/$name.$ext" "golden/$name.$ext"
    elif ! cmp -s "$out/t1/$name.$ext" "golden/$name.$ext"; then
      echo "FAIL $name.$ext differs from golden/$name.$ext: actual output $out/t1/$name.$ext"; fail=1
    fi
  done
done < golden/scenes.txt
[ "$mode" = "--update" ] && echo "golden/ regenerated from $out/t1"
[ $fail = 0 ] && echo "golden: all scenes identical" && rm -rf "$out"
exit $fail
