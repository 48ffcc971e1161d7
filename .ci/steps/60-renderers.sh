#!/usr/bin/env bash
# The PNG is the SVG: every golden scene's SVG is drawn by two renderers
# nobody here wrote, rsvg-convert (librsvg) and headless Chromium (Skia),
# and compared with our PNG of the same drawing by `linework diff`.
# Reported per pair: pixels that differ (pixelmatch's method, colour
# threshold 0.3, antialiasing ignored), and the mean and 99th percentile of
# the colour distance over the drawn pixels. Limits, from what was measured
# (on Debian 12: librsvg 2.54, Chromium 156): the worst pair was crossing-all in
# Chromium with 36 pixels, mean 0.064, p99 0.26 (line crossings: Skia blends
# each polyline on its own, we draw a layer as one union).
# Then it proves the check can fail: an SVG with one line removed, and one
# with a line moved 1 px across, must both be rejected by both renderers.
set -euo pipefail
cd "$(dirname "$0")/../.."
lw=${LINEWORK:-build/linework}
max_px=60 max_mean=0.08 max_p99=0.35 threshold=0.3
tmp=$(mktemp -d /tmp/linework-renderers.XXXXXX)
chrome_flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
  --disable-background-networking --disable-component-update --disable-sync
  --hide-scrollbars --force-device-scale-factor=1)

# size SVG: "W H" of its <svg> element.
size() { sed -n 's/.*<svg [^>]*width="\([0-9]*\)" height="\([0-9]*\)".*/\1 \2/p' "$1" | head -1; }

# render RENDERER SVG OUT.png
render() {
  local w h page
  read -r w h < <(size "$2")
  if [ "$1" = rsvg ]; then
    rsvg-convert "$2" -o "$3"
  else
    page="$3.html"
    printf '<!DOCTYPE html><html><head><style>html,body{margin:0;padding:0;overflow:hidden;background:#fff}img{display:block}</style></head><body><img src="file://%s" width="%s" height="%s"></body></html>\n' \
      "$(realpath "$2")" "$w" "$h" > "$page"
    chromium "${chrome_flags[@]}" --user-data-dir="$(mktemp -d "$tmp/profile.XXXXXX")" \
      --screenshot="$3" --window-size="$w,$h" "file://$(realpath "$page")" >"$3.log" 2>&1
  fi
}

# compare OURS.png OTHER.png LABEL: prints the numbers; status 1 over a limit.
compare() {
  local out px mean p99 status=0
  out=$("$lw" diff "$1" "$2" --threshold "$threshold" --verbose --out "$2.diff.png") || status=$?
  [ "$status" -le 1 ] || { echo "$out"; return 2; }
  px=$(sed -n 's/^[a-z]*: \([0-9]*\) of .*/\1/p' <<< "$out")
  mean=$(sed -n 's/.*mean \([0-9.]*\),.*/\1/p' <<< "$out")
  p99=$(sed -n 's/.*p99 \([0-9.]*\),.*/\1/p' <<< "$out")
  printf '%-28s differing %5s px  mean %s  p99 %s' "$3" "$px" "$mean" "$p99"
  if awk -v p="$px" -v m="$mean" -v q="$p99" -v P="$max_px" -v M="$max_mean" -v Q="$max_p99" \
       'BEGIN { exit !(p <= P && m <= M && q <= Q) }'; then echo "  ok"; else echo "  OVER (diff: $2.diff.png)"; return 1; fi
}

fail=0
while IFS='|' read -r name _; do
  name=$(echo "$name" | xargs); [ -z "$name" ] || [ "${name:0:1}" = "#" ] && continue
  for r in rsvg chromium; do
    render "$r" "golden/$name.svg" "$tmp/$name.$r.png"
    compare "golden/$name.png" "$tmp/$name.$r.png" "$name / $r" || fail=1
  done
done < golden/scenes.txt
[ $fail = 0 ] || { echo "renderers: our PNG and the SVG disagree (files in $tmp)"; exit 1; }

# The check must catch a missing line and a line moved by one pixel: the
# longest visible polyline of the cube, removed or moved 1 px across itself.
python3 - golden/cube.svg "$tmp" <<'PY'
import math, re, sys
src, out = sys.argv[1], sys.argv[2]
text = open(src).read()
vis = text.index('<g id="visible"')
lines = [m for m in re.finditer(r'<polyline class="[a-z]+" points="([^"]*)"/>\n', text) if m.start() > vis]
def pts(m): return [tuple(map(float, p.split(','))) for p in m.group(1).split()]
def length(p): return sum(math.dist(a, b) for a, b in zip(p, p[1:]))
m = max(lines, key=lambda m: length(pts(m)))
p = pts(m)
dx, dy = p[-1][0] - p[0][0], p[-1][1] - p[0][1]
n = math.hypot(dx, dy)
nx, ny = -dy / n, dx / n
moved = ' '.join(f'{x + nx:.3f},{y + ny:.3f}' for x, y in p)
open(f'{out}/missing.svg', 'w').write(text[:m.start()] + text[m.end():])
open(f'{out}/moved.svg', 'w').write(text[:m.start(1)] + moved + text[m.end(1):])
print(f'broken SVGs: the {length(p):.0f} px line at {p[0][0]:.0f},{p[0][1]:.0f} removed, or moved 1 px')
PY
for broken in missing moved; do
  for r in rsvg chromium; do
    render "$r" "$tmp/$broken.svg" "$tmp/$broken.$r.png"
    if compare golden/cube.png "$tmp/$broken.$r.png" "cube, line $broken / $r"; then
      echo "renderers: the check did not notice a $broken line"; exit 1
    fi
    echo "  rejected, as it must be"
  done
done
echo "renderers: rsvg and Chromium draw every golden SVG as our PNG; a missing or moved line fails"
[ -n "${KEEP:-}" ] && echo "files kept in $tmp" || rm -rf "$tmp"
