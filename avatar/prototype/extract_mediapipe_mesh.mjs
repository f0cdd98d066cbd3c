#!/usr/bin/env node
// Converts MediaPipe's canonical face mesh (npm @mediapipe/face_mesh@0.4.1657299874) into the
// project's text mesh format (see avatar/mesh/mesh.h).
//
// Usage:
//   node extract_mediapipe_mesh.mjs PACKAGE_DIR [OUTPUT.mesh]
//   e.g. node avatar/prototype/extract_mediapipe_mesh.mjs /tmp/x/package \
//          avatar/prototype/canonical_face.mesh
// PACKAGE_DIR is the unpacked npm tarball (the folder holding package.json); OUTPUT defaults to
// canonical_face.mesh next to this script. fetch_and_extract.sh does the npm pack and runs this.
//   node extract_mediapipe_mesh.mjs --self-test
// checks the decoder on hand-made packed fields (the pinned file itself uses unpacked ones).
//
// The mesh is not shipped as a file of its own: face_mesh_solution_packed_assets.data packs
// several files back to back, and face_mesh_solution_packed_assets_loader.js lists their byte
// ranges. One of them, geometry_pipeline_metadata_landmarks.binarypb, is a serialized
// mediapipe.face_geometry.GeometryPipelineMetadata whose field 1 is the canonical Mesh3d:
//   Mesh3d { 1: vertex_type (0 = VERTEX_PT), 2: primitive_type (0 = TRIANGLE),
//            3: repeated float vertex_buffer (x y z u v per vertex),
//            4: repeated uint32 index_buffer (3 per triangle) }
// Node has no protobuf library in its stdlib, so a minimal wire-format reader is below.
import { readFileSync, writeFileSync, renameSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const PINNED_VERSION = '0.4.1657299874';
const ASSET_NAME = 'geometry_pipeline_metadata_landmarks.binarypb';
// Byte range documented in docs/data.md for the pinned version; the loader is the authority,
// this only catches a different package being passed in.
const DOCUMENTED_RANGE = { start: 3737848, end: 3757224 };
const VERTEX_COUNT = 468;
const TRIANGLE_COUNT = 898;

function fail(message) {
  console.error(`extract_mediapipe_mesh: ${message}`);
  process.exit(1);
}

// A missing or unreadable input is a user error: say which file, not a stack trace.
function readInput(path, encoding) {
  try {
    return readFileSync(path, encoding);
  } catch (e) {
    fail(`cannot read ${path}: ${e.code ?? e.message} (is the argument the unpacked npm "package" folder?)`);
  }
}

// --- protobuf wire format -------------------------------------------------------------------

class WireReader {
  constructor(bytes) {
    this.bytes = bytes;
    this.pos = 0;
  }
  atEnd() { return this.pos >= this.bytes.length; }
  // Multiplication instead of shifts: JS bit operators truncate to 32 bits.
  varint() {
    let value = 0;
    let scale = 1;
    for (let i = 0; i < 10; ++i) {
      if (this.pos >= this.bytes.length) fail(`truncated varint at byte ${this.pos}`);
      const b = this.bytes[this.pos++];
      value += (b & 0x7f) * scale;
      if ((b & 0x80) === 0) return value;
      scale *= 128;
    }
    fail(`varint longer than 10 bytes at byte ${this.pos}`);
  }
  take(length) {
    if (this.pos + length > this.bytes.length) fail(`truncated field at byte ${this.pos}`);
    const slice = this.bytes.subarray(this.pos, this.pos + length);
    this.pos += length;
    return slice;
  }
  float32() { return fixed32AsFloat(this.take(4)); }
  // Returns { field, wire, value }: value is a number for a varint, else the field's raw bytes
  // (fixed64, length-delimited, fixed32), interpreted by the caller, who knows the type.
  field() {
    const key = this.varint();
    const field = Math.floor(key / 8);
    const wire = key % 8;
    switch (wire) {
      case 0: return { field, wire, value: this.varint() };
      case 1: return { field, wire, value: this.take(8) };
      case 2: return { field, wire, value: this.take(this.varint()) };
      case 5: return { field, wire, value: this.take(4) };
      default: fail(`unsupported wire type ${wire} (field ${field}) at byte ${this.pos}`);
    }
  }
}

function fixed32AsFloat(bytes) {
  return new DataView(bytes.buffer, bytes.byteOffset, 4).getFloat32(0, true);
}

// A repeated float may be packed (one length-delimited run) or not (one fixed32 per element).
function appendFloats(out, f) {
  if (f.wire === 5) { out.push(fixed32AsFloat(f.value)); return; }
  if (f.wire !== 2 || f.value.length % 4 !== 0) fail(`bad float field ${f.field}`);
  const r = new WireReader(f.value);
  while (!r.atEnd()) out.push(r.float32());
}

// A repeated uint32 may be packed (a run of varints) or not (one varint per element).
function appendUint32s(out, f) {
  if (f.wire === 0) { out.push(f.value); return; }
  if (f.wire !== 2) fail(`bad uint32 field ${f.field}`);
  const r = new WireReader(f.value);
  while (!r.atEnd()) out.push(r.varint());
}

function decodeMesh3d(bytes) {
  const mesh = { vertexType: 0, primitiveType: 0, vertices: [], indices: [] };
  const r = new WireReader(bytes);
  while (!r.atEnd()) {
    const f = r.field();
    if (f.field === 1 && f.wire === 0) mesh.vertexType = f.value;
    else if (f.field === 2 && f.wire === 0) mesh.primitiveType = f.value;
    else if (f.field === 3) appendFloats(mesh.vertices, f);
    else if (f.field === 4) appendUint32s(mesh.indices, f);
  }
  return mesh;
}

function decodeCanonicalMesh(bytes) {
  const r = new WireReader(bytes);
  let mesh = null;
  while (!r.atEnd()) {
    const f = r.field();
    if (f.field === 1 && f.wire === 2) mesh = decodeMesh3d(f.value);  // canonical_mesh
  }
  if (!mesh) fail(`${ASSET_NAME} has no canonical_mesh (field 1)`);
  return mesh;
}

// --- locating the asset -----------------------------------------------------------------------

function findAssetRange(packageDir) {
  const loaderPath = join(packageDir, 'face_mesh_solution_packed_assets_loader.js');
  const loader = readInput(loaderPath, 'utf8');
  // The loader ends with loadPackage({...}); the argument is plain JSON.
  const match = loader.match(/loadPackage\((\{"files":.*?\})\);/s);
  if (!match) fail(`${loaderPath}: no loadPackage({"files": ...}) call found`);
  const { files } = JSON.parse(match[1]);
  const entry = files.find((e) => e.filename.endsWith('/' + ASSET_NAME));
  if (!entry) fail(`${loaderPath}: ${ASSET_NAME} is not listed`);
  if (entry.start !== DOCUMENTED_RANGE.start || entry.end !== DOCUMENTED_RANGE.end) {
    fail(`${loaderPath}: ${ASSET_NAME} is at ${entry.start}..${entry.end}, documented ` +
         `${DOCUMENTED_RANGE.start}..${DOCUMENTED_RANGE.end}: not the pinned package?`);
  }
  return entry;
}

// --- geometry checks --------------------------------------------------------------------------

// Sum of the triangles' z-normal components (twice the projected signed area): positive when
// the triangles are counter-clockwise seen from +z, the direction the face looks.
function projectedSignedArea(vertices, triangles) {
  let sum = 0;
  for (const [a, b, c] of triangles) {
    const ax = vertices[5 * a], ay = vertices[5 * a + 1];
    const bx = vertices[5 * b], by = vertices[5 * b + 1];
    const cx = vertices[5 * c], cy = vertices[5 * c + 1];
    sum += (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  }
  return sum;
}

// Consistent orientation means every directed edge occurs at most once.
function checkConsistentOrientation(triangles) {
  const seen = new Set();
  for (const [a, b, c] of triangles) {
    for (const [p, q] of [[a, b], [b, c], [c, a]]) {
      const key = p * VERTEX_COUNT + q;
      if (seen.has(key)) fail(`directed edge ${p}->${q} occurs twice: inconsistent winding`);
      seen.add(key);
    }
  }
}

function formatNumber(x) {
  // Six decimals match the precision of MediaPipe's own text source; -0 printed as 0.
  const s = x.toFixed(6);
  return s === '-0.000000' ? '0.000000' : s;
}

// The pinned asset stores vertex_buffer and index_buffer unpacked; other encoders pack them.
// This plants both encodings, including a multi-byte varint, and checks they decode the same.
function selfTest() {
  const floatBytes = (values) => {
    const b = new Uint8Array(4 * values.length);
    const view = new DataView(b.buffer);
    values.forEach((v, i) => view.setFloat32(4 * i, v, true));
    return Array.from(b);
  };
  const packed = [
    0x08, 0x00, 0x10, 0x00,
    0x1a, 8, ...floatBytes([1.5, -2.25]),  // field 3, wire 2: packed floats
    0x1d, ...floatBytes([7]),              // field 3, wire 5: one unpacked float
    0x22, 4, 0x05, 0xac, 0x02, 0x00,       // field 4, wire 2: packed 5, 300, 0
    0x20, 0x96, 0x01,                      // field 4, wire 0: unpacked 150
    0x28, 0x01,                            // unknown field 5, skipped
  ];
  const metadata = new Uint8Array([0x0a, packed.length, ...packed, 0x18, 0x01]);
  const mesh = decodeCanonicalMesh(metadata);
  const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
  if (!same(mesh.vertices, [1.5, -2.25, 7]) || !same(mesh.indices, [5, 300, 0, 150])) {
    fail(`self-test: decoded ${JSON.stringify(mesh)}`);
  }
  console.log('self-test passed');
}

function main() {
  if (process.argv[2] === '--self-test') { selfTest(); return; }
  const [packageDir, outArg] = process.argv.slice(2);
  if (!packageDir) fail('usage: node extract_mediapipe_mesh.mjs PACKAGE_DIR [OUTPUT.mesh]');
  const here = dirname(fileURLToPath(import.meta.url));
  const outPath = outArg ?? join(here, 'canonical_face.mesh');

  const pkg = JSON.parse(readInput(join(packageDir, 'package.json'), 'utf8'));
  if (pkg.name !== '@mediapipe/face_mesh' || pkg.version !== PINNED_VERSION) {
    fail(`${packageDir} is ${pkg.name}@${pkg.version}, expected @mediapipe/face_mesh@${PINNED_VERSION}`);
  }
  const range = findAssetRange(packageDir);
  const data = readInput(join(packageDir, 'face_mesh_solution_packed_assets.data'));
  if (data.length < range.end) fail(`packed assets file is ${data.length} bytes, shorter than ${range.end}`);
  const mesh = decodeCanonicalMesh(data.subarray(range.start, range.end));

  if (mesh.vertexType !== 0 || mesh.primitiveType !== 0) {
    fail(`unexpected vertex_type ${mesh.vertexType} / primitive_type ${mesh.primitiveType}`);
  }
  if (mesh.vertices.length !== 5 * VERTEX_COUNT) fail(`${mesh.vertices.length} floats, expected ${5 * VERTEX_COUNT}`);
  if (mesh.indices.length !== 3 * TRIANGLE_COUNT) fail(`${mesh.indices.length} indices, expected ${3 * TRIANGLE_COUNT}`);
  if (!mesh.vertices.every(Number.isFinite)) fail('non-finite vertex value');
  if (!mesh.indices.every((i) => i < VERTEX_COUNT)) fail('index out of range');

  let triangles = [];
  for (let t = 0; t < TRIANGLE_COUNT; ++t) triangles.push(mesh.indices.slice(3 * t, 3 * t + 3));
  checkConsistentOrientation(triangles);
  const area = projectedSignedArea(mesh.vertices, triangles);
  // mesh.h requires counter-clockwise seen from +z; flip (swap two corners) if the source is not.
  const flipped = area < 0;
  if (flipped) triangles = triangles.map(([a, b, c]) => [a, c, b]);

  const lines = [
    'likeness-mesh 1',
    `# MediaPipe canonical face mesh, converted from npm @mediapipe/face_mesh@${PINNED_VERSION}`,
    `# (${ASSET_NAME}) by avatar/prototype/extract_mediapipe_mesh.mjs.`,
    '# Copyright 2020 The MediaPipe Authors. Licensed under the Apache License, Version 2.0;',
    '# see avatar/prototype/NOTICE. Vertex order is MediaPipe\'s 468-landmark order.',
    flipped ? '# Triangle winding flipped from the source\'s clockwise to counter-clockwise from +z.'
            : '# Triangle winding as in the source (counter-clockwise from +z).',
    'units cm',
    `vertices ${VERTEX_COUNT}`,
    `triangles ${TRIANGLE_COUNT}`,
  ];
  for (let i = 0; i < VERTEX_COUNT; ++i) {
    lines.push('v ' + mesh.vertices.slice(5 * i, 5 * i + 5).map(formatNumber).join(' '));
  }
  for (const t of triangles) lines.push(`f ${t[0]} ${t[1]} ${t[2]}`);
  const temp = `${outPath}.tmp`;
  writeFileSync(temp, lines.join('\n') + '\n');
  renameSync(temp, outPath);  // a reader never sees half a mesh

  const axis = (k) => {
    const values = Array.from({ length: VERTEX_COUNT }, (_, i) => mesh.vertices[5 * i + k]);
    return `[${Math.min(...values).toFixed(2)}, ${Math.max(...values).toFixed(2)}]`;
  };
  console.log(`wrote ${outPath}: ${VERTEX_COUNT} vertices, ${TRIANGLE_COUNT} triangles, ` +
              `x ${axis(0)} y ${axis(1)} z ${axis(2)}; source winding ` +
              `${flipped ? 'clockwise (flipped)' : 'counter-clockwise (kept)'} from +z`);
}

main();
