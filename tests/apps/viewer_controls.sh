#!/bin/sh
# Drives `aimpc view` with synthetic X input (xdotool, XTEST) under the virtual X server that
# xvfb-run gives it: select the robot's base with a double-click at the window's centre (the
# follow camera looks at it), push it with Ctrl + left drag, pause (space), step (right arrow),
# resume, restart (backspace), quit (q). Prints the viewer's result line.
#   usage: xvfb-run -a -s "-screen 0 1024x768x24" viewer_controls.sh AIMPC_BINARY OUT_FILE
set -eu
"$1" view --scenario balance --max-time 60 > "$2" 2>&1 &
pid=$!
xdotool search --sync --name "aimpc view" > /dev/null
sleep 1
xdotool mousemove 480 360 click --repeat 2 --delay 60 1
sleep 0.3
xdotool keydown ctrl mousedown 1 mousemove_relative --sync 25 0 sleep 0.4 mouseup 1 keyup ctrl
sleep 0.3
xdotool key space
sleep 0.3
xdotool key Right key Right
sleep 0.3
xdotool key space
sleep 0.3
xdotool key BackSpace
sleep 0.5
xdotool key q
wait "$pid"
cat "$2"
