#!/usr/bin/env bash
# The first run installs the packages and builds the programs (a few minutes); later runs reuse
# that build and start in seconds.
# The whole handpick system on one machine with no hardware: robot_server on the simulated
# arm (or, with --virtual-bus, on the real Dynamixel driver talking to handpick-virtual-bus
# over a pseudo-terminal), operator_station with the scripted operator picking a tree of
# fruits, handpick-camera streaming its test pattern (--no-camera: without), and
# handpick-monitor watching. The camera's live video is the operator console's main view: the
# demo prints the console's address (open it in a browser on this machine while it runs).
# Ends with a summary (--json: also one JSON line) and the run's harvest log (every pick, its
# phases and outcome) and its report (harvest-report.html, opens offline), kept in
# ${XDG_STATE_HOME:-~/.local/state}/handpick/demo-runs/TIME/ with their paths printed.
#
#   deploy/run-demo.sh [--fruits N] [--json] [--virtual-bus] [--source FILE] [--domain N]
#                      [--no-camera]
set -euo pipefail
cd "$(dirname "$0")/.."

fruits=20
json=()
virtual_bus=0
camera=1
source_args=(--source scripted)
domain=$(( ($$ % 150) + 50 ))
while (($#)); do
  case "$1" in
    --fruits) fruits=$2; shift 2 ;;
    --json) json=(--json); shift ;;
    --virtual-bus) virtual_bus=1; shift ;;
    --source) source_args=(--source "$2"); shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --no-camera) camera=0; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run-demo: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# The five programs the demo runs, and only what they need: the packages of
# `install-deps.sh --demo` and, on a first run, a build without the tests (deploy/test.sh
# later adds them to the same build directory and reuses every object). A later run asks dpkg
# once (nothing is installed unless a package went missing) and only rebuilds what changed;
# ninja configures again by itself when a CMakeLists.txt changed.
source deploy/ccache-env.sh
if [[ ! -f build/build.ninja ]]; then
  echo "run-demo: first run: installing packages and building the programs takes a few" \
    "minutes (7 on 2 cores, packages included, when last timed by deploy/ci/fresh-demo.sh);" \
    "later runs reuse the build and start in seconds" >&2
else
  echo "run-demo: reusing the build in build/ (only what changed is rebuilt)" >&2
fi
bash deploy/install-deps.sh --demo >&2
if [[ ! -f build/build.ninja ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHANDPICK_BUILD_TESTS=OFF \
    "${handpick_ccache_flags[@]}" >/dev/null
fi
if [[ ${HANDPICK_DEMO_REBUILD:-1} == 1 ]]; then
  cmake --build build -j"$(nproc)" --target robot_server operator_station handpick-monitor \
    handpick-virtual-bus handpick-camera >&2
fi

work=$(mktemp -d /tmp/handpick-demo-XXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT INT TERM

dds=(--domain "$domain" --dds-profile deploy/dds/loopback.xml)
hardware=(--hardware sim)
if ((virtual_bus)); then
  build/robot_server/tools/virtual_bus/handpick-virtual-bus --link "$work/servo-bus" \
    >"$work/virtual-bus.out" 2>"$work/virtual-bus.log" &
  pids+=($!)
  for _ in $(seq 100); do [[ -e $work/servo-bus ]] && break; sleep 0.05; done
  hardware=(--hardware "dynamixel:$work/servo-bus")
fi

echo "run-demo: robot_server (${hardware[*]}) on DDS domain $domain" >&2
# The demo's arm is simulated afresh each run, so its pick journal lives with the run's files.
build/robot_server/server/robot_server "${dds[@]}" "${hardware[@]}" --log-level warn \
  --state-dir "$work" 2>"$work/robot.log" &
robot_pid=$!
pids+=("$robot_pid")
if ((camera)); then
  # Its own process, like on the robot: the camera cannot hold up the arm.
  build/robot_server/camera/handpick-camera "${dds[@]}" --test-source --log-level warn \
    2>"$work/camera.log" &
  pids+=($!)
fi
build/operator_station/monitor/handpick-monitor status "${dds[@]}" >&2 2>/dev/null &
pids+=($!)

# The station's console address (with this start's token) lands in its state folder; the
# run's own, so an address from an earlier run is never shown.
mkdir -p "$work/station"
if ((camera)); then
  (
    for _ in $(seq 300); do
      if [[ -s $work/station/console-url ]]; then
        echo "run-demo: the camera's live video is the console's main view: open" \
          "$(head -n 1 "$work/station/console-url") in a browser on this machine" >&2
        exit 0
      fi
      sleep 0.1
    done
    echo "run-demo: the console wrote no address (is port 8470 taken?); no video page" >&2
  ) &
  pids+=($!)
fi

echo "run-demo: operator_station picking $fruits fruits with the scripted operator" >&2
status=0
STATE_DIRECTORY="$work/station" build/operator_station/station/operator_station "${dds[@]}" "${source_args[@]}" \
  --fruits "$fruits" --auto-start --exit-when-done --log-level warn "${json[@]}" || status=$?
if ((status != 0)); then
  echo "run-demo: operator_station failed ($status); robot log:" >&2
  tail -20 "$work/robot.log" >&2
fi

# The robot's harvest log outlives the run's scratch files: stopped first (it commits the
# session's row on the way out), then kept with the robot's log.
kill "$robot_pid" 2>/dev/null || true
wait "$robot_pid" 2>/dev/null || true
run_dir="${XDG_STATE_HOME:-$HOME/.local/state}/handpick/demo-runs/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$run_dir"
cp "$work"/harvest-log-*.sqlite* "$work/robot.log" "$work/camera.log" "$run_dir/" 2>/dev/null || true
log_file=$(ls "$run_dir"/harvest-log-*.sqlite 2>/dev/null | head -n 1 || true)
if [[ -n $log_file ]]; then
  build/operator_station/monitor/handpick-monitor log --db "$log_file" picks >&2 || true
  echo "run-demo: harvest log $log_file (build/operator_station/monitor/handpick-monitor log --db $log_file picks|sessions|faults)" >&2
  if build/operator_station/monitor/handpick-monitor report "$log_file" \
      --out "$run_dir/harvest-report.html" >/dev/null; then
    echo "run-demo: harvest report $run_dir/harvest-report.html (open it in a browser)" >&2
  fi
else
  echo "run-demo: robot_server left no harvest log in $work; see $run_dir/robot.log" >&2
fi
exit "$status"
