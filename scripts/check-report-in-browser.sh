#!/usr/bin/env bash
# Opens a voxray HTML report in headless Chromium and fails unless the page works there:
#   1. every <img> decoded: the page's load check wrote data-images-loaded="N/N" into <body>,
#      and N is the number of <img> in the DOM;
#   2. no script errors (data-script-errors="0") and nothing on the browser console (a report
#      writes nothing there, so any console line, an uncaught exception or console.error, is a
#      defect);
#   3. every embedded PNG is complete (strict base64, chunk CRCs, IEND, IDAT of the right
#      size), which the browser does not check: it shows a truncated PNG's first rows as loaded;
#   4. a screenshot of the page at 1200x2000 is written to SCREENSHOT.png.
#   scripts/check-report-in-browser.sh REPORT.html SCREENSHOT.png
# VOXRAY_CHROMIUM overrides the browser (default /usr/bin/chromium, Debian's package).
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 REPORT.html SCREENSHOT.png" >&2
  exit 2
fi
report=$1 screenshot=$2
chromium=${VOXRAY_CHROMIUM:-/usr/bin/chromium}
fail() { echo "check-report-in-browser: $report: $*" >&2; exit 1; }

if [ ! -x "$chromium" ]; then
  echo "check-report-in-browser: $chromium not found: install chromium (scripts/install-deps.sh)" >&2
  exit 1
fi
[ -s "$report" ] || fail "no such file, or empty"
url="file://$(realpath "$report")"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Flags for a closed network and a root user: no sandbox (root), no GPU, and none of the
# background connections (updates, sync, QUIC probes) that would be refused and logged.
run_chromium() {  # run_chromium PROFILE_NAME ARGS...: a fresh profile each time, never hangs
  local profile="$work/$1"; shift
  timeout --kill-after=5 60 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" "$@"
}

# 1 and 2: the DOM after the load event, and the console as Chromium logs it to stderr.
run_chromium dom --enable-logging=stderr --v=0 --dump-dom "$url" >"$work/dom.html" 2>"$work/log.txt"
rc=$?
[ $rc -eq 124 ] && fail "Chromium did not finish within 60 s"
[ $rc -eq 0 ] || fail "Chromium exited with status $rc: $(grep -v dbus "$work/log.txt" | tail -5)"

body=$(grep -o '<body[^>]*>' "$work/dom.html" | head -1)
[ -n "$body" ] || fail "Chromium returned no <body> (was this an HTML page?)"
loaded=$(sed -n 's/.*data-images-loaded="\([^"]*\)".*/\1/p' <<<"$body")
errors=$(sed -n 's/.*data-script-errors="\([^"]*\)".*/\1/p' <<<"$body")
[ -n "$loaded" ] || fail "no data-images-loaded on <body>: not a voxray report, or its load check is missing"
[ "$loaded" != pending ] || fail "the page's load check did not run (data-images-loaded is still 'pending')"
ok=${loaded%/*} total=${loaded#*/}
in_dom=$(grep -o '<img[ >]' "$work/dom.html" | wc -l)
[ "$total" = "$in_dom" ] || fail "the load check counted $total images but the DOM has $in_dom"
[ "$ok" = "$total" ] || fail "only $ok of $total images loaded (a broken or truncated data: URI?)"

# Console lines look like: [pid:tid:time:INFO:CONSOLE:125] "message", source: file:///... (125)
console=$(grep -E ':CONSOLE[:(]' "$work/log.txt")
[ -z "$console" ] || fail "the browser console is not empty:
$(sed 's/^[^]]*] /  /' <<<"$console" | head -10)"
[ "$errors" = 0 ] || fail "$errors script error(s) (data-script-errors) though none reached the console log"

# 3: what the browser forgives. A PNG cut short still "loads" (Chromium shows the rows it got,
# and decode() resolves), so every embedded PNG is walked here: strict base64, signature, IHDR
# first, chunk CRCs, IEND last, and IDAT inflating to exactly the rows IHDR promises.
pngs=$(python3 - "$report" <<'PY'
import base64, binascii, re, struct, sys, zlib
html = open(sys.argv[1], encoding="utf-8").read()
uris = re.findall(r'data:image/png;base64,([^"\')\s]*)', html)
for n, text in enumerate(uris, 1):
    def bad(why):
        print(f"embedded PNG {n} of {len(uris)}: {why}"); sys.exit(1)
    try:
        png = base64.b64decode(text, validate=True)
    except binascii.Error as e:
        bad(f"invalid base64 ({e})")
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        bad("no PNG signature")
    at, chunks = 8, []
    while at + 12 <= len(png):
        length, kind = struct.unpack(">I4s", png[at:at + 8])
        data = png[at + 8:at + 8 + length]
        if len(data) != length or at + 12 + length > len(png):
            bad(f"chunk {kind!r} cut short (truncated file)")
        if zlib.crc32(kind + data) != struct.unpack(">I", png[at + 8 + length:at + 12 + length])[0]:
            bad(f"chunk {kind!r} fails its CRC")
        chunks.append((kind, data))
        at += 12 + length
    kinds = [k for k, _ in chunks]
    if not kinds or kinds[0] != b"IHDR":
        bad("IHDR is not the first chunk")
    if kinds[-1] != b"IEND" or at != len(png):
        bad("does not end with IEND (truncated file)")
    w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunks[0][1])
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(colour)
    if channels is None:
        bad(f"unknown colour type {colour}")
    try:
        pixels = zlib.decompress(b"".join(d for k, d in chunks if k == b"IDAT"))
    except zlib.error as e:
        bad(f"IDAT does not inflate ({e})")
    if interlace == 0 and len(pixels) != h * (1 + (w * channels * depth + 7) // 8):
        bad(f"IDAT holds {len(pixels)} bytes, {w}x{h} needs {h * (1 + (w * channels * depth + 7) // 8)}")
print(len(uris))
PY
) || fail "$pngs"

# 4: the screenshot, for a person (or an artifact viewer) to look at.
rm -f "$screenshot"
run_chromium shot --hide-scrollbars --window-size=1200,2000 --screenshot="$(realpath -m "$screenshot")" "$url" \
  >"$work/shot.txt" 2>&1
rc=$?
[ $rc -eq 0 ] || fail "the screenshot run exited with status $rc"
[ -s "$screenshot" ] || fail "no screenshot was written to $screenshot"

echo "check-report-in-browser: $report: all $total images loaded ($pngs embedded PNGs complete), no script or console errors; screenshot $screenshot"
