#!/usr/bin/env bash
# tests/layers.sh [ROOT]: the include direction of stripview's layers (ctest layers.*, label
# cpu). Every #include "X/..." in a layer's .hpp/.cpp must name its own folder or a layer of
# a lower level below; the CPU layers include no GL header, nor does the viewer's model
# (kViewerModel), which of render/ takes only its GL-free headers. ROOT: the source tree (default:
# this one). tests/layers.sh --self-test: shows that a tree breaking each rule fails.
#
# The levels, lowest first; the layers of one level do not include each other (platform
# beside render; analysis beside render, so never GL; video only encodes images).
# shaders/ is the generated embedded_shaders.hpp (render's).
set -uo pipefail
kLevels=(
  "core"
  "io"
  "chain"
  "image shaders"
  "render platform analysis video"
  "viewer"
  "app web embed python"
)
kGlFree="core io chain image analysis video"  # no <GLES2/...>, <EGL/...>, <GL/...>
# The viewer's GL-free model (the scene, settings, ViewerModel and what they are made of,
# tested in the CPU suite): of render/ they include only its GL-free headers.
kViewerModel="scene settings chain_view compare viewer_model viewer_types gestures playback analysis_jobs picture_layout stopwatch"
kGlFreeRender="render_types camera culling"

# folderOf LAYER: where the layer's files are, relative to ROOT.
folderOf() {
  case $1 in
    platform) echo platform ;;
    web) echo web ;;
    embed) echo examples/embed ;;
    python) echo python/src ;;
    shaders) echo "" ;;  # generated into the build tree
    *) echo "src/$1" ;;
  esac
}

check() {
  local root=$1 failures=0 level=0 layer
  declare -A levelOf
  for layers in "${kLevels[@]}"; do
    for layer in $layers; do levelOf[$layer]=$level; done
    level=$((level + 1))
  done
  # A folder of src/ that no level names is a layer nobody placed.
  for dir in "$root"/src/*/; do
    layer=$(basename "$dir")
    if [[ -z ${levelOf[$layer]+x} ]]; then
      echo "FAIL: src/$layer is in no level of tests/layers.sh (place it in kLevels)"
      failures=$((failures + 1))
    fi
  done
  local files=0 includes=0
  for layer in "${!levelOf[@]}"; do
    local folder
    folder=$(folderOf "$layer")
    [[ -n $folder && -d $root/$folder ]] || continue
    local layer_gl_free=0
    [[ " $kGlFree " == *" $layer "* ]] && layer_gl_free=1
    local file
    for file in "$root/$folder"/*.hpp "$root/$folder"/*.cpp; do
      [[ -f $file ]] || continue
      files=$((files + 1))
      local rel=${file#"$root"/} n line target gl_free=$layer_gl_free model=0 stem
      stem=$(basename "${file%.*}")
      if [[ $layer == viewer && " $kViewerModel " == *" $stem "* ]]; then
        gl_free=1 model=1
      fi
      while IFS=: read -r n line; do
        includes=$((includes + 1))
        if [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]]; then
          target=${BASH_REMATCH[1]}
          [[ $target == */* ]] || continue  # a file beside it or a generated one (xdg-shell)
          local to=${target%%/*}
          if [[ -z ${levelOf[$to]+x} ]]; then
            echo "FAIL: $rel:$n includes \"$target\": $to/ is no layer of tests/layers.sh"
            failures=$((failures + 1))
          elif [[ $to != "$layer" && ${levelOf[$to]} -ge ${levelOf[$layer]} ]]; then
            echo "FAIL: $rel:$n includes \"$target\": $layer (level ${levelOf[$layer]}) may not include $to (level ${levelOf[$to]})"
            failures=$((failures + 1))
          elif [[ $model == 1 && $to == render && " $kGlFreeRender " != *" $(basename "$target" .hpp) "* ]]; then
            echo "FAIL: $rel:$n includes \"$target\": the viewer's model is GL-free (of render/: $kGlFreeRender)"
            failures=$((failures + 1))
          elif [[ $model == 1 && $to == viewer && " $kViewerModel " != *" $(basename "$target" .hpp) "* ]]; then
            echo "FAIL: $rel:$n includes \"$target\": the viewer's model includes only the model (tests/layers.sh kViewerModel)"
            failures=$((failures + 1))
          fi
        elif [[ $gl_free == 1 && $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\<((GLES[23]?|EGL|GL)/[^>]+)\> ]]; then
          echo "FAIL: $rel:$n includes <${BASH_REMATCH[1]}>: $layer is a CPU layer (no GL)"
          failures=$((failures + 1))
        fi
      done < <(grep -n '^[[:space:]]*#[[:space:]]*include' "$file")
    done
  done
  if ((files == 0)); then
    echo "FAIL: no layer files under $root"
    return 1
  fi
  echo "layers: $files files, $includes includes checked, $failures failed"
  ((failures == 0))
}

# --self-test: a small tree per rule; the check must pass the clean one and fail each other
# with the line that names the rule.
selfTest() {
  local work status=0
  work=$(mktemp -d)
  trap 'rm -rf "$work"' RETURN
  mkTree() {  # mkTree NAME: the clean tree
    mkdir -p "$1"/src/{core,render,analysis,viewer} "$1"/platform
    printf '#include <vector>\n' > "$1/src/core/a.hpp"
    printf '#include "core/a.hpp"\n#include <GLES2/gl2.h>\n' > "$1/src/render/r.hpp"
    printf '#include "core/a.hpp"\n#include "analysis/e.hpp"\n' > "$1/src/analysis/e.cpp"
    printf '#include "render/r.hpp"\n#include "analysis/e.hpp"\n' > "$1/src/viewer/v.hpp"
    printf '#include "io/text.hpp"\n#include "xdg-shell-client-protocol.h"\n' > "$1/platform/s.cpp"
  }
  expect() {  # expect NAME WANTED: the check fails on tree NAME and says WANTED
    local out
    if out=$(check "$work/$1"); then
      echo "self-test FAIL: $1 passed"; status=1
    elif [[ $out != *"$2"* ]]; then
      echo "self-test FAIL: $1 did not say '$2':"; echo "$out"; status=1
    fi
  }
  mkTree "$work/clean"
  check "$work/clean" > "$work/clean.log" || { echo "self-test FAIL: the clean tree failed"; cat "$work/clean.log"; status=1; }
  mkTree "$work/up"
  printf '#include "viewer/v.hpp"\n' >> "$work/up/src/core/a.hpp"
  expect up 'src/core/a.hpp:2 includes "viewer/v.hpp": core (level 0) may not include viewer'
  mkTree "$work/beside"
  printf '#include "render/r.hpp"\n' >> "$work/beside/src/analysis/e.cpp"
  expect beside 'analysis (level 4) may not include render (level 4)'
  mkTree "$work/gl"
  printf '#  include <EGL/egl.h>\n' >> "$work/gl/src/analysis/e.cpp"
  expect gl 'src/analysis/e.cpp:3 includes <EGL/egl.h>: analysis is a CPU layer'
  mkTree "$work/unplaced"
  mkdir "$work/unplaced/src/scene" && printf '\n' > "$work/unplaced/src/scene/s.hpp"
  expect unplaced 'src/scene is in no level'
  mkTree "$work/unknown"
  printf '#include "scene/s.hpp"\n' >> "$work/unknown/src/viewer/v.hpp"
  expect unknown 'scene/ is no layer'
  mkTree "$work/model"
  printf '#include "render/r.hpp"\n' > "$work/model/src/viewer/scene.hpp"
  expect model 'src/viewer/scene.hpp:1 includes "render/r.hpp": the viewer'"'"'s model is GL-free'
  mkTree "$work/drawer"
  printf '#include "viewer/v.hpp"\n' > "$work/drawer/src/viewer/settings.cpp"
  expect drawer 'src/viewer/settings.cpp:1 includes "viewer/v.hpp": the viewer'"'"'s model includes only the model'
  ((status == 0)) && echo "layers self-test: 8 trees, all judged as expected"
  return $status
}

if [[ ${1:-} == --self-test ]]; then
  selfTest
else
  check "${1:-$(cd "$(dirname "$0")/.." && pwd)}"
fi
