#!/usr/bin/env bash
# Runs a command on a virtual X display (Xvfb, 1600x1200, 24-bit colour), for ParaView's pvbatch
# on a machine without a screen:
#   tools/xvfb.sh pvbatch tools/render_paraview.py out/rd/parts.xmf out/rd/frame_%.2f.png last
# Xvfb chooses a free display itself and names it once it accepts connections (-displayfd), so
# runs side by side do not race for a display number, and it admits local clients without an
# X authority file. -noreset keeps the server from resetting when its last client disconnects:
# a client that connects during a reset is refused ("bad X server connection"). Measured with
# two busy processes beside it: 6 of 15 renders by pvbatch failed so without -noreset, 35 of 35
# passed with it. Exits with the command's status.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: tools/xvfb.sh COMMAND [ARGS...]" >&2; exit 2; }
command -v Xvfb >/dev/null || { echo "xvfb.sh: Xvfb not found (apt-get install xvfb, or tools/setup.sh --tests)" >&2; exit 2; }
tmp=$(mktemp -d)
xvfb_pid=
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
mkfifo "$tmp/display"
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp -ac -noreset 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb_pid=$!
if ! read -r -t 30 display < "$tmp/display"; then
  echo "xvfb.sh: Xvfb did not start: $(tail -n 3 "$tmp/xvfb.log" | tr '\n' ' ')" >&2
  exit 1
fi
set +e
DISPLAY=":$display" "$@"
status=$?
set -e
exit $status
