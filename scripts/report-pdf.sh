#!/bin/sh
# Prints a study's report.html to a PDF with headless Chromium, using the
# report's print stylesheet (A4, no browser header or footer).
#
# Usage: scripts/report-pdf.sh REPORT.html [OUT.pdf]
# OUT.pdf defaults to the report's name with .pdf. The browser is $CHROMIUM,
# else Debian's /usr/bin/chromium. The page's script runs first (the certain
# elements stay collapsed, as on screen).
set -eu
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: $0 REPORT.html [OUT.pdf]" >&2
    exit 2
fi
report=$1
out=${2:-${report%.html}.pdf}
browser=${CHROMIUM:-/usr/bin/chromium}
if [ ! -r "$report" ]; then
    echo "report-pdf: cannot read '$report'" >&2
    exit 2
fi
if [ ! -x "$browser" ]; then
    echo "report-pdf: no browser at '$browser' (install Debian's chromium or set CHROMIUM)" >&2
    exit 2
fi
abs=$(cd "$(dirname "$report")" && pwd)/$(basename "$report")
url=$(printf "%s" "$abs" | sed "s/%/%25/g; s/ /%20/g; s/#/%23/g; s/?/%3F/g")
case "$out" in /*) ;; *) out=$(pwd)/$out ;; esac
tmp="$out.partial.pdf"
rm -f "$tmp"
# A profile of its own, so a running browser is never reused.
profile=$(mktemp -d)
trap 'rm -rf "$profile" "$tmp"' EXIT
"$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --no-first-run --disable-component-update --disable-sync --user-data-dir="$profile" \
    --run-all-compositor-stages-before-draw --virtual-time-budget=10000 \
    --no-pdf-header-footer --print-to-pdf="$tmp" "file://$url" >/dev/null 2>&1 || true
if [ ! -s "$tmp" ]; then
    echo "report-pdf: $browser wrote no PDF for '$report'" >&2
    exit 1
fi
mv "$tmp" "$out"
echo "$out"
