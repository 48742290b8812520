# Sourced by deploy/test.sh and deploy/run-demo.sh: every build compiles through ccache with its
# cache outside the clone (~/.cache/handpick-ccache), so a machine that built once recompiles
# only what changed, whichever of the two built first. CCACHE_DISABLE=1 measures a cold build.
# Depend mode hashes the compiler's own dependency list, so a miss costs no extra preprocessing.
export CCACHE_DIR=${CCACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/handpick-ccache}
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true CCACHE_DEPEND=true
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-4G}
handpick_ccache_flags=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

# "N hits, M misses" since the last `ccache --zero-stats`.
cache_summary() {
  ccache --print-stats | awk -F'\t' '$1 ~ /^(direct|preprocessed)_cache_hit$/ {hit += $2}
    $1 == "cache_miss" {miss = $2} END {printf "ccache: %d hits, %d misses", hit, miss}'
}
