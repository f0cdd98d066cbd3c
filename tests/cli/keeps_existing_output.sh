#!/usr/bin/env bash
# keeps_existing_output.sh LIKENESS WORKDIR: a failing render must leave a previous output as it
# was (outputs are written to a temporary file and renamed), and a good render must replace it.
set -eu
likeness=$1; work=$2
mkdir -p "$work"; out="$work/keep.png"
"$likeness" render --width 64 --height 64 -o "$out" >/dev/null
before=$(sha256sum "$out" | cut -d' ' -f1)
if "$likeness" render --width 64 --height 64 --texture /nonexistent/texture.png -o "$out" 2>/dev/null; then
  echo "render with a missing texture succeeded"; exit 1
fi
[ "$(sha256sum "$out" | cut -d' ' -f1)" = "$before" ] || { echo "failed render changed $out"; exit 1; }
ls "$work" | grep -q '\.tmp$' && { echo "temporary file left behind"; exit 1; }
"$likeness" render --width 64 --height 64 --shading 1 -o "$out" >/dev/null
[ "$(sha256sum "$out" | cut -d' ' -f1)" != "$before" ] || { echo "good render did not replace $out"; exit 1; }
echo ok
