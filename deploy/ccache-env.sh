# Sourced by deploy/test.sh, deploy/run-demo.sh and deploy/ci/sanitize.sh: every build compiles
# through ccache with its cache outside the clone (~/.cache/handpick-ccache), so a machine that
# built once recompiles only what changed, whichever clone or script built first.
# CCACHE_DISABLE=1 measures a cold build. The settings travel in the compiler launcher, not in
# this shell, so a later `ninja -C build` by hand stores and finds the same cache entries.
# Paths are hashed relative to the clone's top (base_dir), so two clones share them; depend
# mode hashes the compiler's own dependency list, so a miss costs no extra preprocessing.
handpick_top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CCACHE_DIR=${CCACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/handpick-ccache}
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-4G}
handpick_launcher="/usr/bin/env;CCACHE_DIR=$CCACHE_DIR;CCACHE_MAXSIZE=$CCACHE_MAXSIZE"
handpick_launcher+=";CCACHE_BASEDIR=$handpick_top;CCACHE_NOHASHDIR=true;CCACHE_DEPEND=true;ccache"
handpick_ccache_flags=(-DCMAKE_CXX_COMPILER_LAUNCHER="$handpick_launcher"
                       -DCMAKE_C_COMPILER_LAUNCHER="$handpick_launcher")

# "N hits, M misses" since the last `ccache --zero-stats`.
cache_summary() {
  ccache --print-stats | awk -F'\t' '$1 ~ /^(direct|preprocessed)_cache_hit$/ {hit += $2}
    $1 == "cache_miss" {miss = $2} END {printf "ccache: %d hits, %d misses", hit, miss}'
}
