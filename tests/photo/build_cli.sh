#!/usr/bin/env bash
# build_cli.sh LIKENESS INPUTS OUT: `likeness build` end to end — the bundled photo, the manual
# points path, photos that need conversion, and bad points files (exit 1, the cause named, the
# existing package untouched).
set -u
likeness=$1 inputs=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect_error REGEX -- COMMAND...: exit status 1 and stderr matching REGEX.
expect_error() {
  local regex=$1; shift 2
  "$@" >/dev/null 2>"$out/stderr.txt"
  local status=$?
  [ $status -eq 1 ] || fail "expected status 1, got $status: $*"
  grep -Eq "$regex" "$out/stderr.txt" || fail "stderr does not match /$regex/: $(cat "$out/stderr.txt")"
}
# expect_warning REGEX PHOTO: builds, and warns.
expect_warning() {
  "$likeness" build "$2" -o "$out/$(basename "$2").avatar" >/dev/null 2>"$out/stderr.txt" || fail "build of $2 failed: $(cat "$out/stderr.txt")"
  grep -Eq "warning: .*$1" "$out/stderr.txt" || fail "no warning /$1/ for $2: $(cat "$out/stderr.txt")"
}

A="$out/astronaut.avatar"
"$likeness" build -o "$A" >"$out/stdout.txt" 2>"$out/stderr.txt" || fail "the default photo does not build: $(cat "$out/stderr.txt")"
for record in "^photo 512 512" "^face_vertices 468" "^eye right" "^eye left" "^mouth mouth.mesh" "^end"; do
  grep -Eq "$record" "$A/avatar.txt" || fail "avatar.txt lacks /$record/"
done
grep -q '"source": "dlib-68"' "$A/points.json" || fail "points.json is not the detected points"

# The manual path: the package's points, edited, rebuild the avatar.
sed 's/"source": "dlib-68"/"source": "manual"/' "$A/points.json" >"$out/edited.json"
"$likeness" build --points "$out/edited.json" -o "$out/manual.avatar" >/dev/null 2>"$out/stderr.txt" || fail "--points build failed: $(cat "$out/stderr.txt")"
grep -q '"source": "manual"' "$out/manual.avatar/points.json" || fail "the manual points were not used"

# Bad points files; a failed build leaves the existing package as it was.
cp -r "$A" "$out/before"
grep -v '"nose_tip"' "$A/points.json" >"$out/missing.json"
expect_error "missing.json.*1 of the 38 points missing: nose_tip" -- "$likeness" build --points "$out/missing.json" -o "$A"
sed 's/"chin": \[[^]]*\]/"chin": [9999.0, 300.0]/' "$A/points.json" >"$out/outside.json"
expect_error "outside.json.*'chin'.*outside the 512x512 image" -- "$likeness" build --points "$out/outside.json" -o "$A"
expect_error "is for a 512x512 image but .*grey.png' is 256x256" -- "$likeness" build "$inputs/grey.png" --points "$A/points.json" -o "$A"
expect_error "no face found in .*no_face.png.*--points" -- "$likeness" build "$inputs/no_face.png" -o "$A"
expect_error "no face found in .*small_face.png" -- "$likeness" build "$inputs/small_face.png" -o "$A"
expect_error "truncated.jpg.*truncated" -- "$likeness" build "$inputs/truncated.jpg" -o "$A"
expect_error "20000x20000 pixels" -- "$likeness" build "$inputs/huge_20000.png" -o "$A"
expect_error "not_a_photo.jpg.*not an image" -- "$likeness" build "$inputs/not_a_photo.jpg" -o "$A"
expect_error "cannot read '/nonexistent/photo.png'" -- "$likeness" build /nonexistent/photo.png -o "$A"
diff -r "$out/before" "$A" >/dev/null || fail "a failed build changed the existing package"
mkdir -p "$out/not-a-package" && echo mine >"$out/not-a-package/keep.txt"
expect_error "not an avatar package" -- "$likeness" build -o "$out/not-a-package"
[ -f "$out/not-a-package/keep.txt" ] || fail "a folder that is not a package was overwritten"
ls -a "$out" | grep -q '\.tmp-' && fail "a temporary package folder was left behind"

# Photos that need conversion build, with a warning saying what was done.
expect_warning "greyscale" "$inputs/grey.png"
expect_warning "alpha channel" "$inputs/alpha.png"
expect_warning "CMYK" "$inputs/cmyk.jpg"
expect_warning "2 faces found.*largest is used" "$inputs/two_faces.jpg"
# EXIF orientation 6: stored on its side, shown upright; the face is only found upright.
"$likeness" build "$inputs/exif_rotated.jpg" -o "$out/exif.avatar" >/dev/null 2>"$out/stderr.txt" || fail "EXIF-rotated photo: $(cat "$out/stderr.txt")"
grep -Eq '"image": \{"width": 256, "height": 256\}' "$out/exif.avatar/points.json" || fail "EXIF photo size"

[ $failures -eq 0 ] && echo "ok" || { echo "$failures failure(s)"; exit 1; }
