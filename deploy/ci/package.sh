#!/usr/bin/env bash
# Packaging CI job: from an already built tree, makes the Debian packages (cpack -G DEB),
# installs them with apt-get as a clean Debian 12 would, runs every installed program's --help
# and --version from /usr/bin, runs a short simulated session from installed paths only
# (robot_server --hardware sim as the packaged system user + operator_station --source
# scripted, installed DDS profile and /etc/handpick configs, private DDS domain), lints the
# systemd units, then purges the packages so the machine is left as found. Prints timings.
#
#   deploy/ci/package.sh [BUILD_DIR]     # root; BUILD_DIR defaults to build/
#
# Environment: HANDPICK_PACKAGE_KEEP=1 leaves the packages installed (to look around).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:-${repo}/build}" && pwd)"
packages=(handpick-common handpick-robot handpick-operator)
work=$(mktemp -d /tmp/handpick-package-XXXX)
chmod 755 "$work"  # the handpick user reaches its state directory inside
domain=$(( ($$ % 150) + 60 ))
started=$(date +%s%N)
step_started=$started
pids=()
user_existed=0
installed=0

say() { echo "package.sh: $*" >&2; }
fail() { say "FAILED: $*"; exit 1; }
# Prints the time of the step that just ended and starts the next one.
step() {
  local now
  now=$(date +%s%N)
  echo "package.sh: [$(seconds_since "$step_started") s] $1" >&2
  step_started=$now
}
# Seconds (one decimal) from `date +%s%N` value $1 to now; bash only (no bc on a clean system).
seconds_since() {
  local tenths=$(( ($(date +%s%N) - $1) / 100000000 ))
  echo "$((tenths / 10)).$((tenths % 10))"
}

cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if ((installed)) && [[ ${HANDPICK_PACKAGE_KEEP:-0} != 1 ]]; then
    apt-get purge -y -q "${packages[@]}" >"$work/purge.log" 2>&1 || cat "$work/purge.log" >&2
    # postrm keeps system users (Debian policy); this job created it, so it removes it.
    if ((!user_existed)) && getent passwd handpick >/dev/null; then userdel handpick || true; fi
    if ((!user_existed)) && getent group handpick >/dev/null; then groupdel handpick || true; fi
  fi
  if ((status != 0)); then
    for log in "$work"/*.log; do [[ -s $log ]] && { echo "--- $log" >&2; tail -20 "$log" >&2; }; done
  fi
  rm -rf "$work"
  echo "package.sh: total $(seconds_since "$started") s," \
    "$([[ $status == 0 ]] && echo passed || echo FAILED)" >&2
}
trap cleanup EXIT

preconditions() {
  [[ $(id -u) == 0 ]] || { say "needs root (apt-get install, the handpick system user)"; exit 2; }
  [[ -f $build/CMakeCache.txt ]] || { say "$build is not a configured build dir"; exit 2; }
  for p in "${packages[@]}"; do
    if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
      say "$p is already installed; remove it first so this job can leave the machine as found"
      exit 2
    fi
  done
  getent passwd handpick >/dev/null && user_existed=1
  return 0
}

build_packages() {
  rm -rf "$build/packages"
  (cd "$build" && cpack -G DEB >"$work/cpack.log" 2>&1) || fail "cpack (see $work/cpack.log)"
  mapfile -t debs < <(ls "$build"/packages/handpick-*.deb)
  ((${#debs[@]} == 3)) || fail "expected 3 packages, cpack made: ${debs[*]}"
  for deb in "${debs[@]}"; do
    say "$(basename "$deb"): $(dpkg-deb -f "$deb" Depends)"
  done
}

install_packages() {
  installed=1
  apt-get install -y -q --no-install-recommends "${debs[@]}" >"$work/install.log" 2>&1 ||
    fail "apt-get install (see install.log)"
  getent passwd handpick >/dev/null || fail "postinst did not create the handpick user"
  id -nG handpick | grep -qw dialout || fail "the handpick user is not in dialout"
  dpkg-query -W -f='${Conffiles}\n' handpick-robot | grep -q /etc/handpick/robot.pbtxt ||
    fail "/etc/handpick/robot.pbtxt is not a conffile of handpick-robot"
  [[ -f /lib/udev/rules.d/99-handpick-dynamixel.rules ]] || fail "udev rule not installed"
}

# Every program the packages put in /usr/bin answers --help and --version with exit 0.
check_programs() {
  mapfile -t programs < <(dpkg -L handpick-robot handpick-operator | grep '^/usr/bin/' | sort)
  ((${#programs[@]} >= 5)) || fail "only ${#programs[@]} programs installed: ${programs[*]}"
  for program in "${programs[@]}"; do
    "$program" --help >"$work/help.out" 2>"$work/help.log" || fail "$program --help"
    version=$("$program" --version) || fail "$program --version"
    [[ $version == "$(basename "$program") "* ]] || fail "$program --version printed '$version'"
    ldd "$program" | grep -q "not found" && fail "$program: $(ldd "$program" | grep 'not found')"
  done
  say "${#programs[@]} programs: ${programs[*]##*/}"
}

# robot_server (as the packaged system user, through its unit's config) + operator_station
# picking one fruit with the scripted operator, everything from installed paths.
simulated_session() {
  local dds=(--domain "$domain" --dds-profile /usr/share/handpick/dds/loopback.xml)
  export HANDPICK_DDS_TAG="package-$$"
  # As systemd's StateDirectory=handpick would: a state directory the handpick user owns.
  install -d -o handpick -g handpick "$work/state"
  # setpriv execs (no session process in between), so $! is robot_server itself.
  (cd / && STATE_DIRECTORY="$work/state" exec setpriv --reuid handpick --regid handpick \
      --init-groups /usr/bin/robot_server --config /etc/handpick/robot.pbtxt --hardware sim \
      "${dds[@]}" --log-level warn --duration 120 2>"$work/robot.log") &
  local robot=$!
  pids+=("$robot")
  (cd / && /usr/bin/operator_station --config /etc/handpick/operator.pbtxt --source scripted \
      --fruits 1 --auto-start --exit-when-done --duration 90 --json "${dds[@]}" \
      --log-level warn >"$work/station.json" 2>"$work/station.log") ||
    fail "operator_station exited with $?"
  /usr/bin/handpick-monitor status --once --timeout 5 "${dds[@]}" >"$work/monitor.out" \
    2>"$work/monitor.log" || fail "handpick-monitor status --once saw no robot"
  kill -TERM "$robot"
  local robot_exit=0
  wait "$robot" || robot_exit=$?
  ((robot_exit == 0)) || fail "robot_server exited with $robot_exit on SIGTERM (robot.log)"
  local summary
  summary=$(tail -1 "$work/station.json")
  say "station summary: $summary"
  # Plain grep: a clean Debian 12 has no python3 or jq.
  json_number "$summary" robot_seen true >/dev/null || fail "the station never saw the robot"
  (($(json_number "$summary" samples) > 0)) || fail "no target was tracked (latency samples 0)"
  (($(json_number "$summary" fruits_picked) >= 1)) || fail "no fruit was picked"
}

# The value of "key": in the one-line JSON $1 (numbers and booleans), or $3 to match exactly.
json_number() {
  local value
  value=$(grep -o "\"$2\":[a-z0-9.]*" <<<"$1" | head -1 | cut -d: -f2)
  [[ -n $value ]] || return 1
  [[ -z ${3:-} || $value == "$3" ]] || return 1
  echo "$value"
}

lint_units() {
  SYSTEMD_LOG_LEVEL=notice systemd-analyze verify --man=no \
    /lib/systemd/system/handpick-robot.service /lib/systemd/system/handpick-operator.service \
    >"$work/verify.log" 2>&1 || fail "systemd-analyze verify: $(cat "$work/verify.log")"
  if grep -i "handpick" "$work/verify.log"; then fail "systemd-analyze verify warned"; fi
}

preconditions
build_packages; step "cpack -G DEB: ${#debs[@]} packages"
install_packages; step "apt-get install ./handpick-*.deb"
check_programs; step "--help and --version of every installed program"
simulated_session; step "simulated session from installed paths (domain $domain)"
lint_units; step "systemd-analyze verify"
