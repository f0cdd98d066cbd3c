#!/usr/bin/env bash
# `likeness say -o` end to end on about 30 s of speech, timed as a user runs it (wall and the
# process's user + system CPU), REPS times; docs/performance.md. The render/encode split of the
# same export comes from say_export_bench.
#   tests/bench/say_export.sh build-release/likeness [REPS] [extra say options, e.g. --samples 1]
set -euo pipefail
likeness=${1:?usage: say_export.sh LIKENESS [REPS] [say options]}
reps=${2:-3}
shift $(( $# >= 2 ? 2 : 1 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
"$likeness" build -o "$work/astronaut.avatar" >/dev/null 2>"$work/build.err" || { cat "$work/build.err"; exit 1; }
# About 12 s at eSpeak's default 175 words per minute; three times is about 30 s.
p="Welcome to the museum. This gallery shows the first photographs taken from orbit, the suits the crews wore, and the small tools they carried. Take your time, and ask me about anything you see."
for i in $(seq "$reps"); do
  /usr/bin/time -f "run $i: %e s wall, %U s user, %S s system, %M KB max RSS" \
    "$likeness" say --avatar "$work/astronaut.avatar" --text "$p $p $p" -o "$work/x.mp4" "$@" 2>&1 | grep -v '^likeness: warning'
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
