#!/usr/bin/env bash
# Serves the web viewer and a folder of results files with Debian's nginx, in the foreground,
# with byte ranges and CORS (scripts/nginx/stripview.conf; docs/web-viewer.md, "Serving"):
#   emcmake cmake -S . -B build-web && cmake --build build-web -j2   # build the viewer first
#   scripts/serve-web.sh [DIR | --site DIR] [--results RUNS] [--listen 127.0.0.1:8080]
#                        [--prefix DIR] [--no-ranges] [--no-cors]
# DIR: the site (default build-web/site), at http://127.0.0.1:8080/ (127.0.0.1 only unless
# --listen says otherwise); RUNS: a folder of results files at /runs/NAME.svr (default: none,
# /runs/ is the site). Without nginx: the site alone through node (web/serve.mjs).
# --prefix keeps nginx's pid, logs (access.log: one line per request with its bytes) and
# temporaries (default: a new temporary folder); --no-ranges serves without byte ranges (what
# a server that ignores Range does: the tests use it); --no-cors leaves out the CORS headers (a
# server that refuses pages of other origins: the tests use it too).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SITE="$HERE/../build-web/site" RESULTS="" LISTEN=127.0.0.1:${PORT:-8080} PREFIX="" RANGES="" CORS=""
while [ $# -gt 0 ]; do
  case "$1" in
    --site) SITE=$2; shift 2 ;;
    --results) RESULTS=$2; shift 2 ;;
    --listen) LISTEN=$2; shift 2 ;;
    --prefix) PREFIX=$2; shift 2 ;;
    --no-ranges) RANGES="max_ranges 0;"; shift ;;
    --no-cors) CORS=1; shift ;;
    -*) echo "serve-web.sh: unknown option '$1' (--site, --results, --listen, --prefix, --no-ranges, --no-cors)" >&2; exit 2 ;;
    *) SITE=$1; shift ;;
  esac
done
NGINX=$(command -v nginx || echo /usr/sbin/nginx)
if [ ! -x "$NGINX" ]; then
  [ -z "$RESULTS" ] || { echo "serve-web.sh: nginx not found (Debian: apt-get install nginx-light)" >&2; exit 2; }
  echo "serve-web.sh: no nginx: the site alone, through node" >&2
  exec node "$HERE/../web/serve.mjs" "$SITE" "${LISTEN##*:}"
fi
[ -d "$SITE" ] || { echo "serve-web.sh: $SITE is not a folder (build the viewer first)" >&2; exit 2; }
[ -n "$RESULTS" ] || RESULTS=$SITE
[ -d "$RESULTS" ] || { echo "serve-web.sh: --results $RESULTS is not a folder" >&2; exit 2; }
[ -n "$PREFIX" ] || PREFIX=$(mktemp -d "${TMPDIR:-/tmp}/stripview-nginx-XXXXXX")
mkdir -p "$PREFIX/tmp"
abs() { (cd "$1" && pwd); }
# Run by root (a container, CI), nginx's workers would be nobody and could not read a private
# folder: they stay the invoking user. Anyone else: nginx runs as that user anyway.
USER_LINE=""
[ "$(id -u)" -ne 0 ] || USER_LINE="user root;"
sed -e "s|@PREFIX@|$(abs "$PREFIX")|g" -e "s|@SITE@|$(abs "$SITE")|g" -e "s|@RESULTS@|$(abs "$RESULTS")|g" \
    -e "s|@LISTEN@|$LISTEN|g" -e "s|@USER@|$USER_LINE|g" -e "s|@RANGES@|$RANGES|g" \
    -e "${CORS:+/@CORS_START@/,/@CORS_END@/d}" -e "/@CORS_START@\|@CORS_END@/d" \
    "$HERE/nginx/stripview.conf" > "$PREFIX/nginx.conf"
echo "serve-web.sh: http://$LISTEN/ (results: $RESULTS at /runs/; logs in $PREFIX)" >&2
exec "$NGINX" -p "$PREFIX" -c "$PREFIX/nginx.conf" -e "$PREFIX/error.log" -g "daemon off;"
