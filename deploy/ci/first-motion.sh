#!/usr/bin/env bash
# How long `deploy/run-demo.sh` takes to move the arm: seconds from its start to the first
# joint state stamped after that start with a joint moving faster than 0.01 rad/s (the move to
# picking-ready), and to the first one that applied a target of the station's (the arm follows
# the hand), watched by handpick-monitor. For an already built tree (the demo's rebuild check
# included); the figures are in docs/benchmarks.md (the newcomer's table).
#
#   deploy/ci/first-motion.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
monitor=build/operator_station/monitor/handpick-monitor
[[ -x $monitor ]] || { echo "first-motion: build the tree first (deploy/run-demo.sh)" >&2; exit 2; }
domain=$(( ($$ % 100) + 120 ))
log=$(mktemp /tmp/handpick-first-motion-XXXX.log)
started=$(date +%s%N)
deploy/run-demo.sh --fruits 1 --domain "$domain" >"$log" 2>&1 &
demo=$!
coproc MONITOR { timeout 120 "$monitor" echo joint_state --json --domain "$domain" \
                   --dds-profile deploy/dds/loopback.xml 2>/dev/null; }
stop_all() {
  kill "$demo" "$MONITOR_PID" 2>/dev/null || true
  pkill -f "echo joint_state --json --domain $domain" || true
  wait 2>/dev/null || true
  rm -f "$log"
}
trap stop_all EXIT
moved=""
started_us=$((started / 1000))
# A joint state stamped after the start (not one of a robot left running on this domain) with a
# joint moving.
moving_since_start() {
  grep -oE '"(time_us|velocity_rad_s)":-?[0-9.e+-]+' <<<"$1" | tr ':' ' ' |
    awk -v since="$started_us" '$1 == "\"time_us\"" { fresh = ($2 >= since) }
      $1 == "\"velocity_rad_s\"" && ($2 > 0.01 || $2 < -0.01) { moving = 1 }
      END { exit !(fresh && moving) }'
}
# The first motion is the move to picking-ready; then the arm follows the hand (a joint state
# that applied a target of the station's).
following=""
while read -r line <&"${MONITOR[0]}"; do
  now_ms=$(( ($(date +%s%N) - started) / 1000000 ))
  if [[ -z $moved ]] && moving_since_start "$line"; then moved=$now_ms; fi
  if [[ -n $moved ]] && grep -qE '"applied_target_seq":[1-9]' <<<"$line"; then
    following=$now_ms
    break
  fi
done
seconds() { echo "$(($1 / 1000)).$(printf %03d $(($1 % 1000)))"; }
if [[ -z $following ]]; then
  echo "first-motion: the arm did not move and follow the hand within 120 s; the demo printed:" >&2
  cat "$log" >&2
  exit 1
fi
echo "first-motion: the arm moved $(seconds "$moved") s and followed the hand" \
     "$(seconds "$following") s after deploy/run-demo.sh started"
