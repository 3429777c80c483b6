#!/bin/sh
# What README command 2 (.ci/run) costs from a fresh clone: .ci/cost.sh [WORK_DIR]
# Clones this checkout's HEAD into WORK_DIR (default: a new folder under /tmp), with ../shared beside
# it as CI has it, and runs `CCACHE_DISABLE=1 /usr/bin/time -v sh .ci/run` there, recording
# - WORK_DIR/time.log: the whole run's user + system CPU and wall time;
# - WORK_DIR/phases.log: every 2 s, the CPU of the finished children of .ci/run's shell and of
#   tests/sanitize/run.sh's shell, with the step each is on, so each step's CPU is the difference
#   between two lines (deps, configure, g++ build, g++ suite, then the sanitized configure, build, suite);
# - WORK_DIR/objects.log: user, system and wall seconds of every compile and link (a launcher that
#   only times; CMake reads it from CMAKE_CXX_COMPILER_LAUNCHER and CMAKE_CXX_LINKER_LAUNCHER);
# - WORK_DIR/load.log: the load average every 30 s (CPU seconds inflate a little on a busy machine);
# then prints the CPU per build tree and per target. Takes as long as CI (15-25 min on 2 cores).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
D=${1:-$(mktemp -d /tmp/probebake-cost.XXXX)}
mkdir -p "$D"
D=$(cd "$D" && pwd)
git clone -q "$root" "$D/probebake"
[ -d "$root/../shared" ] && ln -s "$(cd "$root/../shared" && pwd)" "$D/shared"
cat > "$D/timecc.sh" <<'LAUNCHER'
#!/bin/sh
out=unknown prev=""
for a in "$@"; do [ "$prev" = "-o" ] && out=$a; prev=$a; done
case $out in /*) ;; *) out=$PWD/$out ;; esac
exec /usr/bin/time -a -o "$TIMECC_LOG" -f "%U %S %e $out" "$@"
LAUNCHER
chmod +x "$D/timecc.sh"
(while true; do echo "$(date +%T) $(cut -d' ' -f1-3 /proc/loadavg)"; sleep 30; done) > "$D/load.log" &
loadpid=$!
cd "$D/probebake"
TIMECC_LOG="$D/objects.log" CMAKE_CXX_COMPILER_LAUNCHER="$D/timecc.sh" CMAKE_CXX_LINKER_LAUNCHER="$D/timecc.sh" \
  CCACHE_DISABLE=1 /usr/bin/time -v -o "$D/time.log" sh .ci/run > "$D/ci.log" 2>&1 &
runpid=$!
tck=$(getconf CLK_TCK)
(seen=""
 while kill -0 $runpid 2>/dev/null; do
   for sh in $(pgrep -f '^sh (\.ci/run|tests/sanitize/run\.sh)$'); do
     [ "$(readlink /proc/$sh/cwd 2>/dev/null)" = "$D/probebake" ] || continue
     cpu=$(awk -v t="$tck" '{ sub(/^.*\) /, ""); printf "%.1f", ($14 + $15) / t }' /proc/$sh/stat 2>/dev/null) || continue
     child=$(pgrep -P $sh | head -n 1 || true)
     step=$([ -n "$child" ] && tr '\0' ' ' < /proc/$child/cmdline 2>/dev/null | cut -c1-90 || true)
     case "$seen" in *"|$sh $step|"*) ;; *)
       seen="$seen|$sh $step|"
       echo "$(date +%T) $(tr '\0' ' ' < /proc/$sh/cmdline) children_cpu=$cpu now: $step" ;;
     esac
   done
   sleep 2
 done) > "$D/phases.log" 2>&1 &
status=0
wait $runpid || status=$?
kill $loadpid
echo "sh .ci/run exit $status; logs in $D"
grep -E "User time|System time|Elapsed" "$D/time.log"
python3 - "$D/objects.log" <<'SUMMARY'
import collections, re, sys
trees = collections.defaultdict(lambda: collections.defaultdict(float))
for line in open(sys.argv[1]):
    p = line.split()
    if len(p) < 4 or not re.match(r"^[0-9.]+$", p[0]):
        continue
    tree = "clang (build-sanitize)" if "/build-sanitize/" in p[3] else "g++ (build)"
    m = re.search(r"CMakeFiles/([^/]+)\.dir/", p[3])
    trees[tree][m.group(1) if m else "link " + p[3].rsplit("/", 1)[-1]] += float(p[0]) + float(p[1])
for tree, targets in trees.items():
    print("%s: %.0f s of CPU in compiles and links" % (tree, sum(targets.values())))
    for name, cpu in sorted(targets.items(), key=lambda kv: -kv[1])[:15]:
        print("  %7.1f  %s" % (cpu, name))
SUMMARY
exit $status
