#!/usr/bin/env bash
# The newcomer's first run, timed: a fresh clone in a brand-new Debian 12 root (the base root
# that ../shared/tools/fresh-debian-check keeps) runs `deploy/run-demo.sh --fruits N`, which
# installs its packages, builds the four programs and picks. Needs root.
#
#   deploy/ci/fresh-demo.sh [--fruits N]        (default 2; FRESH_BASE as fresh-debian-check)
set -euo pipefail
repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
base=${FRESH_BASE:-/var/tmp/handpick-fresh-base}
fruits=2
[[ ${1:-} == --fruits ]] && fruits=$2
[[ $(id -u) == 0 ]] || { echo "fresh-demo: needs root" >&2; exit 2; }
if [[ ! -f $base/.complete ]]; then
  echo "fresh-demo: no base root in $base; run ../shared/tools/fresh-debian-check once" >&2
  exit 2
fi
root=$(mktemp -d /var/tmp/handpick-demo-root-XXXX)
cleanup() {
  findmnt -rn -o TARGET | grep "^$root/" | sort -r |
    while read -r m; do umount -l "$m" 2>/dev/null || true; done
  rm -rf --one-file-system "$root"
}
trap cleanup EXIT
cp -a "$base/." "$root/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
mount -t proc proc "$root/proc"; mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"; mount --bind /dev/pts "$root/dev/pts"
git clone -q "$repo" "$root/work/project"
SECONDS=0
chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
  bash -c "cd /work/project && deploy/run-demo.sh --fruits $fruits"
echo "fresh-demo: deploy/run-demo.sh --fruits $fruits finished in ${SECONDS} s" \
     "on a fresh Debian 12 root"
