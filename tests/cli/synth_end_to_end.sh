#!/usr/bin/env bash
# synth_end_to_end.sh LIKENESS OUT: text -> motion track + WAV + labels -> plot; the WAV back
# through the recorded-speech path with its transcript; and the text path's bad input.
set -eu
likeness=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }

text="Welcome to the museum. Please press the button."
# --rate 150: at eSpeak's default 175 words/minute the aligner refuses this sentence as not
# fitting (a known limit, docs/speech-alignment.md: wider beams would accept wrong transcripts).
"$likeness" synth --text "$text" --rate 150 --fps 25 -o "$out/text.motion" --wav "$out/text.wav" \
  --lab "$out/text.lab" --textgrid "$out/text.TextGrid" > "$out/text.log"
head -1 "$out/text.motion" | grep -qx "likeness-motion 1" || fail "not a motion track"
grep -q "^fps 25$" "$out/text.motion" || fail "fps not 25"
frames=$(awk '$1=="frames"{print $2}' "$out/text.motion")
duration=$(awk '$1=="duration"{print $2}' "$out/text.motion")
# One frame per 1/25 s of speech (rounding either way).
awk -v f="$frames" -v d="$duration" 'BEGIN{exit !(d > 1.5 && f >= int(d*25) && f <= int(d*25)+2)}' \
  || fail "frames $frames for $duration s"
grep -q " P$" "$out/text.lab" || fail "no P in the labels (please)"
grep -q "IntervalTier" "$out/text.TextGrid" || fail "TextGrid has no tier"
[ "$(head -c 4 "$out/text.wav")" = "RIFF" ] || fail "WAV has no RIFF header"

"$likeness" plot "$out/text.motion" -o "$out/text.png" > /dev/null
[ "$(head -c 4 "$out/text.png" | tail -c 3)" = "PNG" ] || fail "plot is not a PNG"

# Monophone set and another frame rate.
"$likeness" synth --text "$text" --set monophone --fps 60 -o "$out/mono.motion" > /dev/null
grep -q "^fps 60$" "$out/mono.motion" || fail "fps not 60"

# The same speech through the recorded-speech path: the aligner must find the words again,
# so the phone count is close to eSpeak's own.
"$likeness" synth --audio "$out/text.wav" --transcript "$text" --fps 25 -o "$out/audio.motion" \
  --lab "$out/audio.lab" > /dev/null
n_text=$(grep -vc " SIL" "$out/text.lab")
n_audio=$(grep -vc " SIL" "$out/audio.lab")
awk -v a="$n_audio" -v t="$n_text" 'BEGIN{exit !(a >= t*0.8 && a <= t*1.25)}' \
  || fail "aligned $n_audio phones for eSpeak's $n_text"

# Output kept when a later run fails.
cp "$out/text.motion" "$out/before.motion"
if "$likeness" synth --text "   " -o "$out/text.motion" 2> "$out/blank.err"; then fail "blank text accepted"; fi
grep -q "nothing to say" "$out/blank.err" || fail "blank text: $(cat "$out/blank.err")"
cmp -s "$out/text.motion" "$out/before.motion" || fail "a failed run changed the old track"

# Too long: a megabyte of text is refused with the limit named, quickly.
head -c 1000000 /dev/zero | tr '\0' 'a' | fold -w 60 > "$out/huge.txt"
if "$likeness" synth --text-file "$out/huge.txt" -o "$out/huge.motion" 2> "$out/huge.err"; then fail "1 MB accepted"; fi
grep -Eq "2000|too long|at most" "$out/huge.err" || fail "1 MB: $(cat "$out/huge.err")"
[ ! -e "$out/huge.motion" ] || fail "a refused text left a track"

# Control characters and odd UTF-8 are spoken around, never a crash.
"$likeness" synth --text $'Hello\x01\x02 world\x7f \xff\xfe caf\xc3\xa9 42 Mr. Smith..' -o "$out/odd.motion" \
  2> "$out/odd.err" > /dev/null || fail "odd text: $(cat "$out/odd.err")"
echo "ok"
