#!/usr/bin/env bash
# train_end_to_end.sh LIKENESS DATA WORK: `likeness train` on real GRID clips (first 12), then a
# rerun that must skip every finished stage, then bad inputs that must be named and counted.
set -u
likeness=$1; data=$2; work=$3
fail() { echo "FAIL: $*"; exit 1; }
[ -d "$data/video" ] || fail "GRID data not found at $data (../shared/data/grid-s1)"
rm -rf "$work"; mkdir -p "$work"

"$likeness" train --data "$data" --out "$work/model" --work "$work/work" --limit 12 >"$work/out1" 2>"$work/err1" \
  || fail "first run failed: $(tail -5 "$work/err1")"
grep -q "trained: 12 clips listed" "$work/out1" || fail "unexpected summary: $(cat "$work/out1")"
for f in motion_basis.txt landmarks.txt hmm_monophone.txt hmm_tied.txt; do
  [ -s "$work/model/$f" ] || fail "missing $f"
done
# The HMMs were trained inside the acoustic phone segments (every clip aligned, 100 fps features).
grep -q "phone segments at 100 fps" "$work/err1" || fail "not trained on phone segments: $(grep 'hmm:' "$work/err1" | head -3)"
ls "$work/work/phones" | grep -c '\.phones$' | grep -qx 12 || fail "expected 12 phone files in WORK/phones"
grep -qx "fps 100" "$work/model/hmm_tied.txt" || fail "the tied set does not record its 100 fps feature rate"
ls "$work/model" | grep -q '\.tmp$' && fail "temporary file left in the model folder"
# The rest offset (the photograph's passing expression) needs 3 (N + 1) = 30 training clips: from
# 11 it would do harm (rest_stage.h), so none is written.
grep -q "rest: 11 training clips with phones and a track, 30 needed: no rest offset" "$work/err1" \
  || fail "rest stage: $(grep 'rest:' "$work/err1")"
[ -e "$work/model/rest_offset.txt" ] && fail "a rest offset fitted from 11 clips"
# Word-boundary corrections learned from the 11 training clips; on those clips they must not make
# the word boundaries worse (a sign error in the fit would).
[ -s "$work/model/boundary_corrections.txt" ] || fail "missing boundary_corrections.txt"
head -1 "$work/model/boundary_corrections.txt" | grep -qx "likeness-boundary-corrections 1" || fail "bad corrections file"
line=$(grep "boundaries, training clips: word boundaries median" "$work/err1") || fail "no boundary figures: $(grep boundaries "$work/err1")"
read -r before after < <(echo "$line" | sed -E 's|.*median / p90 ([0-9]+) / [0-9]+ ms -> ([0-9]+) / .*|\1 \2|')
[ "$after" -le "$before" ] || fail "corrections made the training clips' boundaries worse: $line"

"$likeness" train --data "$data" --out "$work/model" --work "$work/work" --limit 12 >"$work/out2" 2>"$work/err2" \
  || fail "second run failed"
grep -q "12 clips: 12 tracked (12 of all from the cache)" "$work/err2" || fail "tracks were not reused: $(grep clips "$work/err2")"
grep -q "phones: 12 clips aligned (12 from the cache), 0 failed" "$work/err2" || fail "phone alignments were not reused: $(grep phones: "$work/err2")"
grep -q "motion: outputs are up to date, skipped" "$work/err2" || fail "motion stage not skipped"
grep -q "hmm: outputs are up to date, skipped" "$work/err2" || fail "hmm stage not skipped"

# Other HMM options on the same inputs retrain (the stage compares its settings, not only times),
# and a rest offset fitted to the old HMMs goes with them.
echo "stale" > "$work/model/rest_offset.txt"
"$likeness" train --data "$data" --out "$work/model" --work "$work/work" --limit 12 --stages hmm --tree-min-gain 30 \
  >"$work/out4" 2>"$work/err4b" || fail "run with another tree floor failed: $(tail -3 "$work/err4b")"
grep -q "hmm: outputs are up to date" "$work/err4b" && fail "HMMs not retrained after the tree floor changed"
[ -e "$work/model/rest_offset.txt" ] && fail "rest_offset.txt left beside retrained HMMs"
grep -q "hmm: removed rest_offset.txt" "$work/err4b" || fail "the removal is not logged"

# Without corrections the table must go (say/synth/eval would apply it to HMMs that never saw it)
# and the HMMs be retrained; with them again it comes back.
"$likeness" train --data "$data" --out "$work/model" --work "$work/work" --limit 12 --stages hmm --no-boundary-corrections \
  >"$work/out5" 2>"$work/err5" || fail "run without corrections failed: $(tail -3 "$work/err5")"
[ -e "$work/model/boundary_corrections.txt" ] && fail "boundary_corrections.txt left beside HMMs trained without it"
grep -q "hmm: outputs are up to date" "$work/err5" && fail "HMMs not retrained without the corrections"
"$likeness" train --data "$data" --out "$work/model" --work "$work/work" --limit 12 --stages hmm \
  >"$work/out6" 2>"$work/err6" || fail "run with corrections again failed"
[ -s "$work/model/boundary_corrections.txt" ] || fail "boundary_corrections.txt not written again"

# Without audio alignments (no phones folder) the HMMs fall back to embedded re-estimation on the
# video alone, whatever the state alignment option says, and no boundary table is written.
mkdir -p "$work/video_only"; cp "$work/work/alphas.txt" "$work/video_only/"
"$likeness" train --data "$data" --out "$work/model_video_only" --work "$work/video_only" --limit 12 --stages hmm \
  >"$work/out7" 2>"$work/err7" || fail "video-only HMM training failed: $(tail -3 "$work/err7")"
grep -q "hmm: .* monophones, .* dev utterances" "$work/err7" || fail "not the embedded fallback: $(grep 'hmm:' "$work/err7" | head -3)"
[ -s "$work/model_video_only/hmm_tied.txt" ] || fail "video-only training wrote no tied set"
[ -e "$work/model_video_only/boundary_corrections.txt" ] && fail "a boundary table without any phones"

# Bad inputs: a text file posing as a video, an align file with a bad line, an unpaired video.
bad=$work/bad; mkdir -p "$bad/video" "$bad/align"
for id in bbaf2n bbaf3s bbaf4p bbaf5a; do
  ln -s "$(readlink -f "$data/video/$id.mp4")" "$bad/video/$id.mp4"; cp "$data/align/$id.align" "$bad/align/"
done
rm "$bad/video/bbaf5a.mp4"; echo "not a video" > "$bad/video/bbaf5a.mp4"
printf '0 100 sil\nthis is not a line\n' > "$bad/align/bbaf4p.align"
ln -s "$(readlink -f "$data/video/bbal6n.mp4")" "$bad/video/bbal6n.mp4"
"$likeness" train --data "$bad" --out "$work/badmodel" --work "$work/badwork" --stages track,motion \
  >"$work/out3" 2>"$work/err3" || fail "a run with some bad files must go on: $(tail -3 "$work/err3")"
grep -q "bbaf4p.align.*:2:" "$work/err3" || fail "bad align line not named: $(cat "$work/err3")"
grep -q "bbal6n" "$work/err3" || fail "unpaired video not named"
grep -q "1 failed" "$work/err3" || fail "the fake video is not counted as failed: $(grep failed "$work/err3")"

# An empty data folder is a clear error (exit status 1).
mkdir -p "$work/empty/video" "$work/empty/align"
"$likeness" train --data "$work/empty" --out "$work/emptymodel" 2>"$work/err4"; status=$?
[ $status -eq 1 ] || fail "empty data folder: exit status $status"
grep -q "no usable clips" "$work/err4" || fail "empty data folder: $(cat "$work/err4")"
echo ok
