#!/usr/bin/env bash
# Makes assets/viewer_case1_x045.png: the Rerun web viewer showing case 1 at 0.90 V_DC (time
# series and the 3-D aircraft in body-freedom flutter), rendered by Debian's headless Chromium
# with its software rasterizer. Everything is served on 127.0.0.1 only.
#
#     apt-get install chromium      # once; plus Node.js with npm
#     bash assets/screenshot/make.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
cd "$root"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/flexfly-target}"
RERUN="${RERUN:-$(command -v rerun || echo "$HOME/.cache/flexfly-venv/bin/rerun")}"
FLEXFLY="${FLEXFLY:-}"
if [ -z "$FLEXFLY" ]; then cargo build --release --quiet; FLEXFLY="$CARGO_TARGET_DIR/release/flexfly"; fi
tmp="$(mktemp -d)"
server=""
# The pip `rerun` is a wrapper that starts the viewer as a child: stop the whole process group.
trap '[ -n "$server" ] && kill -- "-$server" 2>/dev/null; rm -rf "$tmp"' EXIT
# Stop at 1.8 s (before the amplitude limit) with a modest exaggeration, so the viewer's default
# camera frames the aircraft rather than the largest excursion.
"$FLEXFLY" simulate scenarios/case1_x045.toml --quiet --set simulation.duration=1.8 --exaggerate 2 --save "$tmp/case1.rrd" > /dev/null
if (exec 3<>/dev/tcp/127.0.0.1/9090) 2>/dev/null; then echo "port 9090 is in use (an old viewer?)" >&2; exit 1; fi
setsid "$RERUN" --serve-web --bind 127.0.0.1 --web-viewer-port 9090 --port 9886 "$tmp/case1.rrd" > "$tmp/serve.log" 2>&1 &
server=$!
for _ in $(seq 60); do grep -q "9090" "$tmp/serve.log" 2>/dev/null && break; sleep 0.5; done
url="http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9886%2Fproxy"
(cd "$here" && [ -d node_modules/puppeteer-core ] || npm install --silent --no-audit --no-fund)
node "$here/shot.mjs" "$url" "$root/assets/viewer_case1_x045.png" "${WAIT_S:-45}"
echo "wrote assets/viewer_case1_x045.png" >&2
