#!/usr/bin/env bash
# Remakes every picture under docs/images/ (and docs/images/gallery/) with the command the docs
# page shows next to it (docs/testing.md: the table of pictures). One line per picture.
#
#   scripts/docs-images.sh            build build/stripview (or take STRIPVIEW_BIN), make all
#   scripts/docs-images.sh --no-web   leave out the web viewer's two screenshots (they need the
#                                     Emscripten build in build-web/ and chromium; kept as they are)
#   scripts/docs-images.sh --only N   only the pictures whose name contains N (e.g. compare-)
#   scripts/docs-images.sh --list     print "part picture" for each picture and exit, building
#                                     and drawing nothing (tests/docs_images.sh checks the docs
#                                     against this list)
#
# Each picture is written to a hidden file beside its place first and moved over the old one
# only when its command succeeded, so a failed run leaves the old picture, never half a new one.
# After a change to fonts, legends or the renderer: run this and commit the pictures it changed.
set -euo pipefail
cd "$(dirname "$0")/.."

web=1 list=0 only=
while [[ $# -gt 0 ]]; do
  case $1 in
    --no-web) web=0 ;;
    --list) list=1 ;;
    --only) [[ $# -ge 2 ]] || { echo "docs-images.sh: --only needs a name" >&2; exit 2; }; only=$2; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "docs-images.sh: unknown option $1 (--no-web, --only NAME, --list)" >&2; exit 2 ;;
  esac
  shift
done

images=docs/images
# The web pictures need the Emscripten build: say so before drawing anything else.
if [[ $list == 0 && $web == 1 && ! -f build-web/site/stripview.js ]] &&
   [[ -z $only || web-viewer.png == *"$only"* || web-viewer-plots.png == *"$only"* ]]; then
  echo "docs-images.sh: no build-web/site/stripview.js (emcmake cmake -S . -B build-web, then cmake --build build-web --target stripview_web stripview_web_page, as scripts/test-web.sh does; or pass --no-web)" >&2
  exit 2
fi
work=
cleanup() { [[ -n $work ]] && rm -rf "$work"; rm -f "$images"/.new-* "$images"/gallery/.new-*; }
trap cleanup EXIT

# Builds stripview and the demo runs the pages' commands read (a.svr/chain.svr: the default demo,
# b.svr: 3 mm misalignment), once, before the first picture that needs them.
bin=${STRIPVIEW_BIN:-}
prepared=0
prepare() {
  [[ $prepared == 1 ]] && return
  prepared=1
  if [[ -z $bin ]]; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
    [[ -f build/CMakeCache.txt ]] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build -j"$(nproc)" --target stripview >/dev/null
    bin=build/stripview
  fi
  bin=$(realpath "$bin")
  work=$(mktemp -d)
  "$bin" demo -o "$work/chain.svr" >/dev/null
  ln -s chain.svr "$work/a.svr"
  "$bin" demo -o "$work/b.svr" --misalignment 0.003 >/dev/null
}

count=0 started=$SECONDS
# picture PART NAME COMMAND...: runs COMMAND (in the folder holding chain.svr, a.svr, b.svr) with
# @OUT replaced by a temporary .png beside docs/images/NAME, then moves it into place.
picture() {
  local part=$1 name=$2; shift 2
  if [[ $list == 1 ]]; then echo "$part $name"; return; fi
  [[ -z $only || $name == *"$only"* ]] || return 0
  prepare
  local dest=$images/$name
  local tmp
  tmp=$(dirname "$dest")/.new-$(basename "$dest")
  local args=() a t0=$SECONDS
  for a in "$@"; do a=${a//@BIN/$bin}; args+=("${a//@OUT/$PWD/$tmp}"); done
  local shown=${show:-$*}
  shown=${shown//@BIN/stripview}; shown=${shown//@OUT/$name}
  if ! (cd "$work" && "${args[@]}") >"$work/log" 2>&1 || [[ ! -s $tmp ]]; then
    echo "FAILED $name: $shown" >&2
    cat "$work/log" >&2
    exit 1
  fi
  mv -f "$tmp" "$dest"
  count=$((count + 1))
  echo "$dest  ($part, $((SECONDS - t0)) s): $shown"
}

# --- demo: README's first pictures, as scripts/demo.sh draws them (render's default 1280x720) ---
picture demo chain-zoomauto.png @BIN render -o @OUT --zoom auto
picture demo chain-zoom1.png @BIN render -o @OUT --zoom 1
picture demo chain-tight-span-zoom1.png @BIN render -o @OUT --zoom 1 --focus 790:829 --width 960 --height 540
picture demo chain-tight-span-zoomauto.png @BIN render -o @OUT --zoom auto --focus 790:829 --width 960 --height 540

# --- colour: docs/cli.md "Colour by a field or by what the plates do" ---
picture colour chain-tight-span-curvature.png @BIN render -o @OUT --focus 790:829 --width 960 --height 540 \
  --color-by curvature --colormap coolwarm
picture colour chain-max-stress.png @BIN render chain.svr -o @OUT --color-by max:field:stress --width 800 --height 450

# --- analysis: docs/analysis.md and the README's Pictures ---
picture analysis map-stress-by-position.png @BIN map chain.svr --quantity field:stress --by position -o @OUT \
  --width 800 --height 440
picture analysis map-stress-by-plate.png @BIN map chain.svr --quantity field:stress --by plate -o @OUT \
  --width 800 --height 440
picture analysis history-demo.png @BIN history chain.svr --plates 280,545 --probe 0.13,0.085,0 \
  --quantity strain,field:stress -o @OUT --width 800 --height 440

# --- compare: docs/compare.md (a.svr: the demo, 1.5 mm misalignment; b.svr: 3 mm) ---
picture compare compare-side.png @BIN render a.svr --compare b.svr -o @OUT --width 1280 --height 480
picture compare compare-diff.png @BIN render a.svr --compare b.svr --color-by diff:stress -o @OUT \
  --width 960 --height 540
picture compare compare-overlay.png @BIN render a.svr --compare b.svr --compare-layout overlay -o @OUT \
  --width 960 --height 540
picture compare compare-map.png @BIN map a.svr --compare b.svr --quantity field:stress -o @OUT \
  --width 800 --height 500

# --- solver: docs/solver-writer.md, SVG drawn from the demo's bodies and a small run's export
# (scripts/solver-drawings.py: the same script's --check is the ctest docs.solver_frames) ---
for drawing in plate field sheave pins; do
  picture solver "solver-$drawing.svg" /usr/bin/python3 "$PWD/scripts/solver-drawings.py" --bin @BIN \
    --drawing "$drawing" -o @OUT
done

# --- gallery: docs/cli.md "Gallery: the paper's figures", `stripview gallery -o DIR` (one run
# draws all of scenes/gallery/; each is then moved into place like the others) ---
gallery_picture() {
  local name=$1
  show="stripview gallery -o DIR (DIR/$name.png, scenes/gallery/$name.json)" \
    picture gallery "gallery/$name.png" bash -c \
    '[[ -d gallery ]] || "$0" gallery -o gallery >/dev/null || exit 1; cp "gallery/$1.png" "$2"' @BIN "$name" @OUT
}
for scene in scenes/gallery/*.json; do gallery_picture "$(basename "$scene" .json)"; done

# --- web: docs/web-viewer.md, the page in chromium (needs build-web/site: scripts/test-web.sh's
# Emscripten build; the scripts take the picture and write it where they are told) ---
web_picture() {
  local name=$1 script=$2
  if [[ $list == 0 && $web == 0 ]]; then
    [[ -z $only || $name == *"$only"* ]] && echo "$images/$name  (web, skipped: --no-web): node $script"
    return 0
  fi
  show="node $script OUT (chromium, build-web/site)" picture web "$name" env NODE_PATH=/usr/share/nodejs STRIPVIEW_BIN=@BIN node "$PWD/$script" @OUT
}
web_picture web-viewer.png scripts/readme-screenshot.mjs
web_picture web-viewer-plots.png scripts/readme-plots-screenshot.mjs

[[ $list == 1 ]] || echo "docs-images.sh: $count pictures in $((SECONDS - started)) s"
