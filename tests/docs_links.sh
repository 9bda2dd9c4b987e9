#!/usr/bin/env bash
# tests/docs_links.sh [ROOT]: the docs hold together (ctest docs.links, label cpu). Every
# relative link and picture (`[..](path#anchor)`, `<img src=..>`, `<a href=..>`) in README.md,
# BENCHMARKS.md, docs/*.md and examples/*/README.md names a file that exists, an `#anchor` is a
# heading of the page it points to (GitHub's anchors: lower case, ASCII letters, digits, `-`
# and `_` kept, spaces as `-`, a repeated heading `-1`, `-2`, ...), and README.md, the front
# page, is at most 250 lines. Fenced code blocks and `code spans` are not read for links or
# headings. ROOT: the source tree (default: this one).
# tests/docs_links.sh --self-test: shows that a tree breaking each rule fails.
set -uo pipefail
kMaxReadmeLines=250

# anchorsOf FILE: the anchors of FILE's headings, one a line.
anchorsOf() {
  LC_ALL=C awk '
    /^[ ]*(```|~~~)/ { fenced = !fenced; next }
    fenced { next }
    /^#+[ \t]/ {
      s = $0
      sub(/^#+[ \t]+/, "", s); sub(/[ \t]+#*[ \t]*$/, "", s)
      s = tolower(s)
      gsub(/[^a-z0-9 _-]/, "", s); gsub(/ /, "-", s)
      if (s in seen) { seen[s]++; print s "-" seen[s] } else { seen[s] = 0; print s }
    }' "$1"
}

# linksOf FILE: "LINE TARGET" for each link and picture in FILE outside code.
linksOf() {
  LC_ALL=C awk '
    /^[ ]*(```|~~~)/ { fenced = !fenced; next }
    fenced { next }
    {
      s = $0
      gsub(/`[^`]*`/, "", s)
      while (match(s, /\]\([^) ]*/)) { print NR, substr(s, RSTART + 2, RLENGTH - 2); s = substr(s, RSTART + RLENGTH) }
      s = $0; gsub(/`[^`]*`/, "", s)
      while (match(s, /(src|href)="[^"]*"/)) {
        t = substr(s, RSTART, RLENGTH); sub(/^[a-z]+="/, "", t); sub(/"$/, "", t)
        print NR, t; s = substr(s, RSTART + RLENGTH)
      }
    }' "$1"
}

# check ROOT: prints one line per broken rule; exit status 1 when any.
check() {
  local root=$1 bad=0 file dir line target path anchor where
  local files=()
  for file in "$root/README.md" "$root/BENCHMARKS.md" "$root"/docs/*.md "$root"/examples/*/README.md; do
    [[ -f $file ]] && files+=("$file")
  done
  if [[ ! -f $root/README.md ]]; then
    echo "README.md: missing"; return 1
  fi
  local lines
  lines=$(wc -l < "$root/README.md")
  if (( lines > kMaxReadmeLines )); then
    echo "README.md: $lines lines, more than $kMaxReadmeLines: it is the front page; move the rest to a page under docs/"
    bad=1
  fi
  for file in "${files[@]}"; do
    dir=$(dirname "$file")
    while read -r line target; do
      [[ -z $target || $target =~ ^[a-zA-Z][a-zA-Z0-9+.-]*: ]] && continue  # https:, mailto:, data:
      path=${target%%#*}
      anchor=""
      [[ $target == *#* ]] && anchor=${target#*#}
      where=${file#"$root"/}:$line
      if [[ -z $path ]]; then
        path=$file
      else
        path=$dir/$path
      fi
      if [[ ! -e $path ]]; then
        echo "$where: link $target: no such file"
        bad=1
      elif [[ -n $anchor && $path == *.md ]] && ! anchorsOf "$path" | grep -qxF -- "$anchor"; then
        echo "$where: link $target: no heading with the anchor #$anchor in ${path#"$root"/}"
        bad=1
      fi
    done < <(linksOf "$file")
  done
  return $bad
}

# selfTest: a small tree that passes, then one broken rule at a time, each of which must fail
# with its own line.
selfTest() {
  local failures=0 out
  tmp=$(mktemp -d) || exit 1  # global: the EXIT trap runs after this function has returned
  trap 'rm -rf "$tmp"' EXIT
  make_tree() {
    rm -rf "$tmp/t"; mkdir -p "$tmp/t/docs/images"
    printf 'png' > "$tmp/t/docs/images/a.png"
    cat > "$tmp/t/README.md" <<'EOF'
# Front
See [the page](docs/page.md#two-words-here), [its repeat](docs/page.md#repeat-1), [a site](https://example.org/x#y).
<img src="docs/images/a.png" width="49%"> and `[not a link](nowhere.md)`.
```sh
[also not a link](nowhere.md)
```
EOF
    cat > "$tmp/t/docs/page.md" <<'EOF'
# Page
## Two words: `here`
## Repeat
## Repeat
![a picture](images/a.png) [back](../README.md#front) [self](#page)
```
# not a heading
```
EOF
  }
  expect() {  # expect WHAT PATTERN: check fails with a line matching PATTERN
    local out
    if out=$(check "$tmp/t"); then
      echo "self-test: $1 passed the check"; failures=$((failures + 1))
    elif ! grep -q -- "$2" <<<"$out"; then
      echo "self-test: $1 failed without '$2': $out"; failures=$((failures + 1))
    fi
  }
  make_tree
  if ! out=$(check "$tmp/t"); then echo "self-test: the good tree failed: $out"; failures=$((failures + 1)); fi
  make_tree; rm "$tmp/t/docs/images/a.png"
  expect "a missing picture" "README.md:3: link docs/images/a.png: no such file"
  make_tree; sed -i 's#docs/page.md#docs/gone.md#' "$tmp/t/README.md"
  expect "a missing page" "README.md:2: link docs/gone.md#two-words-here: no such file"
  make_tree; sed -i 's/## Two words/## Three words/' "$tmp/t/docs/page.md"
  expect "a missing anchor" "no heading with the anchor #two-words-here in docs/page.md"
  make_tree; sed -i '3,$d' "$tmp/t/docs/page.md"
  expect "a missing repeated heading" "no heading with the anchor #repeat-1"
  make_tree; sed -i 's/# not a heading/# Not a page/; s/\[self\](#page)/[self](#not-a-page)/' "$tmp/t/docs/page.md"
  expect "a heading inside code" "no heading with the anchor #not-a-page"
  make_tree; yes 'line' | head -n $((kMaxReadmeLines + 1)) >> "$tmp/t/README.md"
  expect "a long README" "README.md: 257 lines, more than $kMaxReadmeLines"
  if ((failures)); then echo "docs_links self-test: $failures failed"; exit 1; fi
  echo "docs_links self-test: every rule fails a tree that breaks it"
}

if [[ ${1:-} == --self-test ]]; then
  selfTest
  exit 0
fi
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
if out=$(check "$root"); then
  echo "docs: every link and picture of README.md and docs/ resolves; README.md is $(wc -l < "$root/README.md") lines"
else
  echo "$out"
  exit 1
fi
