#!/usr/bin/env bash
# Validates every shader in shaders/ with glslangValidator in strict GLSL ES 1.00 mode, with
# every combination of the defines the renderer prepends, at the smallest batch size the
# GLES2 minimum of 128 vertex uniform vectors allows. Mesa compiles GLSL that WebGL (ANGLE)
# rejects, so this is the check CI can run without a browser. The shaders in must_fail/ are
# controls that the strict configuration has to reject (while loops, non-constant loop
# bounds, fragment uniform arrays indexed by a varying); if one passes, the check is broken.
#
# usage: validate_shaders.sh SHADER_DIR STRIPS_PER_BATCH
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shaders=$1
batch=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
checked=0

# validate FILE CONF DEFINES...: the defines go right after the #version line.
validate() {
  local file=$1 conf=$2; shift 2
  local name
  name=$(basename "$file")
  local out="$work/${name%.*}-$checked.${name##*.}"
  { head -n 1 "$file"; for d in "$@"; do echo "#define $d"; done; tail -n +2 "$file"; } > "$out"
  checked=$((checked + 1))
  if ! glslangValidator "$conf" "$out" > "$work/log" 2>&1; then
    echo "FAIL $name with [$*]:"; cat "$work/log"; failed=$((failed + 1))
  fi
}

for vert in "$shaders"/*.vert; do
  if grep -q STRIPS_PER_BATCH "$vert"; then
    for simplified in "" STRIP_SIMPLIFIED; do
      for ends in "" STRIP_NO_RIGID_ENDS; do
        for normal in "" STRIP_ROTATED_NORMAL; do
          for parity in "" STRIP_PARITY; do
            defs=("STRIPS_PER_BATCH $batch")
            for d in $simplified $ends $normal $parity; do defs+=("$d"); done
            validate "$vert" "$here/gles2-vertex.conf" "${defs[@]}"
          done
        done
      done
    done
  elif grep -q BODIES_PER_BATCH "$vert"; then
    validate "$vert" "$here/gles2-vertex.conf" "BODIES_PER_BATCH $batch"
    validate "$vert" "$here/gles2-vertex.conf" "BODIES_PER_BATCH $batch" BODY_PARITY
  else
    validate "$vert" "$here/gles2-vertex.conf"
  fi
done
for frag in "$shaders"/*.frag; do
  validate "$frag" "$here/gles2-fragment.conf"
  if grep -q FIELD_COLORS "$frag"; then validate "$frag" "$here/gles2-fragment.conf" FIELD_COLORS; fi
  if grep -q CLIP_PLANE "$frag"; then
    validate "$frag" "$here/gles2-fragment.conf" CLIP_PLANE
    if grep -q FIELD_COLORS "$frag"; then validate "$frag" "$here/gles2-fragment.conf" CLIP_PLANE FIELD_COLORS; fi
  fi
done
for bad in "$here"/must_fail/*.frag; do
  checked=$((checked + 1))
  if glslangValidator "$here/gles2-fragment.conf" "$bad" > /dev/null 2>&1; then
    echo "FAIL control $(basename "$bad") was accepted: the strict configuration is not strict"
    failed=$((failed + 1))
  fi
done
echo "$((checked - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
