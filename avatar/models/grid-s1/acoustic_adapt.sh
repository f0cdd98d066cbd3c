#!/bin/bash
# Train-time speaker adaptation of PocketSphinx's en-us acoustic model to one GRID speaker: an
# MLLR transform (SphinxTrain's bw + mllr_solve, the CMU Sphinx adaptation recipe) that the
# aligner loads with `likeness eval --acoustic-adaptation acoustic.mllr` (SphinxModelPaths::mllr).
# Runs at train time only; nothing here is needed at run time. Figures: docs/evaluation.md.
#
# Usage: acoustic_adapt.sh DATA_DIR HMM_LOG WORK_DIR OUT_FILE [N_CLIPS]
#   DATA_DIR  GRID layout: video/<id>.mp4 and align/<id>.align
#   HMM_LOG   the hmm stage's hmm_log.txt: its dev_clip ids are never used here (held out)
#   WORK_DIR  scratch (WAV, MFCC, statistics; about 200 MB for 400 clips)
#   OUT_FILE  the transform (e.g. avatar/models/grid-s1/acoustic.mllr), written atomically
#   N_CLIPS   training clips used, evenly spread over the non-dev clips by id (default 400)
# Needs the Debian packages sphinxtrain, sphinxbase-utils, pocketsphinx-en-us, ffmpeg,
# python3-numpy (Debian python3). Measured on the project's loaded 2-core machine: about 12 min
# for 400 clips, most of it decoding the videos (1.5 min for features + bw + mllr_solve).
set -euo pipefail
[ $# -ge 4 ] || { sed -n 7,15p "$0"; exit 2; }
DATA=$(realpath "$1"); HMM_LOG=$(realpath "$2"); WORK=$3; OUT=$4; N=${5:-400}
HERE=$(dirname "$(realpath "$0")")
MODEL=/usr/share/pocketsphinx/model/en-us/en-us
DICT=/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict
ST=/usr/lib/sphinxtrain
for f in "$ST/bw" "$ST/mllr_solve" "$(command -v sphinx_fe)" "$(command -v pocketsphinx_mdef_convert)" "$MODEL/means"; do
  [ -x "$f" ] || [ -f "$f" ] || { echo "acoustic_adapt: missing '$f' (install sphinxtrain sphinxbase-utils pocketsphinx-en-us)" >&2; exit 1; }
done
mkdir -p "$WORK"/{wav,mfc,model,accum}
OUT_ABS=$(realpath -m "$OUT")
cd "$WORK"

# The clips: every k-th non-dev clip with an align file (never a dev clip: they measure this).
grep '^dev_clip ' "$HMM_LOG" | awk '{print $2}' | sort > dev_ids.txt
[ -s dev_ids.txt ] || { echo "acoustic_adapt: no dev_clip lines in '$HMM_LOG'" >&2; exit 1; }
for v in "$DATA"/video/*.mp4; do id=$(basename "$v" .mp4); [ -f "$DATA/align/$id.align" ] && echo "$id"; done \
  | sort | comm -23 - dev_ids.txt > train_all.txt
awk -v n="$N" -v total="$(wc -l < train_all.txt)" 'BEGIN { step = total / n } NR - 1 >= cnt * step { print; cnt++ }' \
  train_all.txt | head -n "$N" > train.fileids
[ -z "$(comm -12 train.fileids dev_ids.txt)" ] || { echo "acoustic_adapt: a dev clip in the training list" >&2; exit 1; }

# Audio (16 kHz mono, as the aligner decodes it) and transcripts: the align file's words.
: > train.transcription
while read -r id; do
  [ -s "wav/$id.wav" ] || ffmpeg -nostdin -loglevel error -y -i "$DATA/video/$id.mp4" -vn -ac 1 -ar 16000 -c:a pcm_s16le "wav/$id.wav"
  echo "<s> $(awk '$3 != "sil" && $3 != "sp" { printf "%s ", $3 }' "$DATA/align/$id.align")</s> ($id)" >> train.transcription
done < train.fileids
# Features with the model's own front end (feat.params).
sphinx_fe -argfile "$MODEL/feat.params" -samprate 16000 -c train.fileids -di wav -do mfc -ei wav -eo mfc -mswav yes > fe.log 2>&1

# bw takes one pronunciation per word (no alternates): GRID's vocabulary with the one spoken,
# cmudict's first except the letter "a" (EY, not AH).
awk '{ for (i = 2; i < NF - 1; i++) print $i }' train.transcription | sort -u > vocab.txt
: > grid.dict
while read -r w; do
  if [ "$w" = a ]; then echo "a EY" >> grid.dict
  else grep -m1 "^$w " "$DICT" >> grid.dict || { echo "acoustic_adapt: '$w' not in $DICT" >&2; exit 1; }; fi
done < vocab.txt

# The model as bw reads it: text mdef, and mixture weights unpacked from the 8-bit sendump.
cp "$MODEL"/{means,variances,transition_matrices,noisedict,feat.params} model/
pocketsphinx_mdef_convert -text "$MODEL/mdef" model/mdef.txt > mdef.log 2>&1
/usr/bin/python3 "$HERE/acoustic_sendump_to_mixw.py" "$MODEL/sendump" model/mixture_weights

# Statistics (feature settings as feat.params: 1s_c_d_dd in three 13-coefficient streams),
# then one global MLLR class (means and variances).
"$ST/bw" -hmmdir model -moddeffn model/mdef.txt -ts2cbfn .ptm. -feat 1s_c_d_dd -svspec 0-12/13-25/26-38 \
  -cmn batch -agc none -dictfn grid.dict -fdictfn model/noisedict -ctlfn train.fileids \
  -lsnfn train.transcription -cepdir mfc -cepext mfc -accumdir accum > bw.log 2>&1
"$ST/mllr_solve" -meanfn model/means -varfn model/variances -outmllrfn mllr.tmp -accumdir accum > mllr_solve.log 2>&1
mv mllr.tmp "$OUT_ABS.tmp" && mv "$OUT_ABS.tmp" "$OUT_ABS"
echo "acoustic_adapt: $(wc -l < train.fileids) clips -> $OUT_ABS ($(grep 'overall>' bw.log | tail -1))"
