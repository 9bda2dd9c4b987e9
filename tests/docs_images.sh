#!/usr/bin/env bash
# tests/docs_images.sh [ROOT]: every picture of the docs is made by scripts/docs-images.sh
# (ctest docs.images, label cpu). The pictures that README.md, BENCHMARKS.md and docs/*.md show
# from docs/images/, and every file under docs/images/, must be among the pictures that
# `scripts/docs-images.sh --list` names (which draws nothing, so this stays cheap); and each
# name the script lists must be a file there. So a new picture without a line in the script,
# or a line whose picture is gone, fails. ROOT: the source tree (default: this one).
# tests/docs_images.sh --self-test: shows that a tree breaking each rule fails.
set -uo pipefail

# check ROOT: one line per picture that breaks a rule; exit status 1 when any.
check() {
  local root=$1 bad=0 listed name file
  if ! listed=$(bash "$root/scripts/docs-images.sh" --list | awk '{ print $2 }' | sort -u) || [[ -z $listed ]]; then
    echo "scripts/docs-images.sh --list failed or named no picture"
    return 1
  fi
  local -A made=()
  while read -r name; do made[$name]=1; done <<<"$listed"
  has() { [[ -n ${made[$1]:-} ]]; }
  # Shown in a page: README.md's and BENCHMARKS.md's docs/images/X, docs/*.md's images/X.
  local shown=()
  for file in "$root/README.md" "$root/BENCHMARKS.md" "$root"/docs/*.md; do
    [[ -f $file ]] || continue
    while read -r name; do
      [[ -n $name ]] && shown+=("${file#"$root"/}: $name")
    done < <(grep -o 'images/[A-Za-z0-9_./-]*\.\(png\|jpg\|jpeg\|svg\|gif\|pdf\)' "$file" | sed 's|^images/||' | sort -u)
  done
  local entry
  for entry in "${shown[@]}"; do
    name=${entry#*: }
    has "$name" || { echo "${entry%%: *} shows images/$name, which scripts/docs-images.sh does not make"; bad=1; }
  done
  # On disk: every file under docs/images/.
  while read -r file; do
    name=${file#"$root/docs/images/"}
    has "$name" || { echo "docs/images/$name: no line of scripts/docs-images.sh makes it"; bad=1; }
  done < <(find "$root/docs/images" -type f ! -name '.*' | sort)
  # Listed: each is a file.
  while read -r name; do
    [[ -f $root/docs/images/$name ]] || { echo "scripts/docs-images.sh makes $name, which is not in docs/images/"; bad=1; }
  done <<<"$listed"
  return $bad
}

selfTest() {
  local tmp fails=0 out
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' RETURN
  local here
  here=$(cd "$(dirname "$0")/.." && pwd)
  # A tree like this one: the script, the gallery scenes it lists, the pages and empty pictures.
  fresh() {
    rm -rf "$tmp/t"; mkdir -p "$tmp/t/scripts" "$tmp/t/scenes" "$tmp/t/docs/images/gallery"
    cp "$here/scripts/docs-images.sh" "$tmp/t/scripts/"
    cp -r "$here/scenes/gallery" "$tmp/t/scenes/"
    cp "$here/README.md" "$tmp/t/"; cp "$here"/docs/*.md "$tmp/t/docs/"
    local n
    while read -r _ n; do : >"$tmp/t/docs/images/$n"; done < <(bash "$here/scripts/docs-images.sh" --list)
  }
  expect() {  # expect WHAT PATTERN: check fails with a line matching PATTERN
    if out=$(check "$tmp/t"); then echo "self-test: $1 passed"; fails=1
    elif ! grep -q -- "$2" <<<"$out"; then echo "self-test: $1: wrong message: $out"; fails=1; fi
  }
  fresh
  check "$tmp/t" >/dev/null || { echo "self-test: the copied tree fails: $(check "$tmp/t")"; fails=1; }
  fresh; echo '![new](images/new-plot.png)' >>"$tmp/t/docs/analysis.md"; : >"$tmp/t/docs/images/new-plot.png"
  expect "a page showing a picture the script does not make" 'docs/analysis.md shows images/new-plot.png'
  fresh; : >"$tmp/t/docs/images/gallery/extra.png"
  expect "a file in docs/images the script does not make" 'docs/images/gallery/extra.png: no line'
  fresh; rm "$tmp/t/docs/images/history-demo.png"
  expect "a listed picture that is gone" 'makes history-demo.png, which is not'
  [[ $fails == 0 ]] && echo "self-test: ok"
  return $fails
}

if [[ ${1:-} == --self-test ]]; then selfTest; exit; fi
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
check "$root" && echo "docs: every picture of README.md and docs/ is made by scripts/docs-images.sh ($(bash "$root/scripts/docs-images.sh" --list | wc -l) pictures)"
