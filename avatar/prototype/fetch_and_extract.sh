#!/usr/bin/env bash
# Regenerates avatar/prototype/canonical_face.mesh from the pinned npm package.
# Usage: avatar/prototype/fetch_and_extract.sh [OUTPUT.mesh]
# Needs node >= 20 and npm (network access to the npm registry). The tarball is unpacked in a
# temporary directory and deleted afterwards: it is never committed.
set -euo pipefail

readonly PACKAGE='@mediapipe/face_mesh@0.4.1657299874'
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
output="${1:-$here/canonical_face.mesh}"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

(cd "$work" && npm pack --silent "$PACKAGE" >/dev/null)
tar -xzf "$work"/mediapipe-face_mesh-*.tgz -C "$work"
node "$here/extract_mediapipe_mesh.mjs" "$work/package" "$output"
