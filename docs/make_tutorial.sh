#!/usr/bin/env bash
# The pictures and printouts of docs/tutorial.md, made by linework.
#   docs/make_tutorial.sh LINEWORK           regenerate docs/tutorial/ (look at every picture)
#   docs/make_tutorial.sh LINEWORK --check   regenerate into a temporary directory and fail
#                                            if any file differs from docs/tutorial/, if a
#                                            command below is not in docs/tutorial.md verbatim,
#                                            or if the tutorial quotes a line no printout has
# Each line of COMMANDS is what the tutorial shows after "linework ", run
# from the repository root; output paths are under docs/tutorial/.
set -euo pipefail
lw=$(realpath "$1"); mode=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
COMMANDS=$(cat <<'END'
render assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --stage 1 --annotate vertices,axes -o docs/tutorial/p1-frame.png
render assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --up 0.5,1,0 --stage 2 --annotate vertices,axes -o docs/tutorial/p1-rolled.png
explain assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --vertices 8 > docs/tutorial/p1-explain.txt
render assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --stage 2 --annotate vertices,axes -o docs/tutorial/p2-perspective.png
render assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --ortho 1.1 --stage 2 --annotate vertices,axes -o docs/tutorial/p2-orthographic.png
explain assets/cube.gltf --size 480x360 --eye 2.2,1.7,2.9 --target 0.5,0.5,0.5 --ortho 1.1 --left-handed --vertices 8 --format markdown > docs/tutorial/p2-explain-ortho.md
render assets/crossing.gltf --size 480x360 --stage 3 --annotate splits -o docs/tutorial/p3-splits.png
explain segment 1,1 4,5 4,1 0,4 > docs/tutorial/p3-segment.txt
render assets/crossing.gltf --size 480x360 --hidden dashed --annotate rays -o docs/tutorial/p4-rays.png
explain ray 0.5,0.5,0 0,0,-1 0,0,-2 0,2,-2 2,0,-2 > docs/tutorial/p4-ray.txt
render assets/crossing.gltf --size 960x720 --hidden dashed --annotate edges -o docs/tutorial/p4-edges.png
explain edge assets/crossing.gltf 13 --size 960x720 > docs/tutorial/p4-edge.txt
END
)
out=docs/tutorial
[ "$mode" = "--check" ] && out=$(mktemp -d /tmp/linework-tutorial.XXXXXX)
mkdir -p "$out"
fail=0
while IFS= read -r cmd; do
  run=${cmd//docs\/tutorial\//$out/}
  if [[ "$run" == *" > "* ]]; then
    # shellcheck disable=SC2086
    "$lw" ${run% > *} > "${run##* > }"
  else
    # shellcheck disable=SC2086
    "$lw" $run
  fi
  if [ "$mode" = "--check" ] && ! grep -qF -- "linework $cmd" docs/tutorial.md; then
    echo "FAIL docs/tutorial.md does not show: linework $cmd"; fail=1
  fi
done <<< "$COMMANDS"
if [ "$mode" = "--check" ]; then
  # Every line quoted in a ``` block of the tutorial is a line of some printout.
  while IFS= read -r line; do
    [ "$line" = "  ..." ] && continue
    grep -qxF -- "$line" "$out"/*.txt "$out"/*.md || { echo "FAIL docs/tutorial.md quotes a line no printout has: $line"; fail=1; }
  done < <(awk '/^```/ { inside = !inside; next } inside' docs/tutorial.md)
  for f in "$out"/*; do
    name=$(basename "$f")
    if ! cmp -s "$f" "docs/tutorial/$name"; then
      echo "FAIL docs/tutorial/$name is stale: regenerate with docs/make_tutorial.sh build/linework (new: $f)"; fail=1
    fi
  done
  for f in docs/tutorial/*; do
    [ -e "$out/$(basename "$f")" ] || { echo "FAIL docs/tutorial/$(basename "$f") is made by no command"; fail=1; }
  done
  [ $fail = 0 ] && echo "tutorial: every picture and printout is up to date" && rm -rf "$out"
fi
exit $fail
