#!/usr/bin/env node
// Independent decode of a .rrd file for the test suite: the framing and protobuf are read here
// (a few lines, from app/rerun/README.md), every chunk's Arrow IPC payload is parsed by the npm
// `apache-arrow` package (a library we did not write). Prints one JSON document on stdout:
//   { header, messages: [{kind, store, compression, chunk: {entity_path, chunk_id, num_rows,
//     fields: [{name, type, nullable, metadata, children}], columns: {name: [values per row]}}}],
//     footer }
// Usage: node tests/web/rrd_decode.cjs FILE.rrd   (exit 1 with a message on any decode error)
'use strict';
const fs = require('fs');
const path = require('path');
const { createRequire } = require('module');
const root = path.resolve(__dirname, '..', '..');
const requireWeb = createRequire(path.join(root, 'assets', 'web', 'package.json'));
const arrow = requireWeb('apache-arrow');

function fail(msg) { process.stderr.write(`rrd_decode: ${msg}\n`); process.exit(1); }

// --- protobuf: just enough of the wire format (varint, fixed64, length-delimited) ---
function readVarint(buf, pos) {
  let result = 0n, shift = 0n;
  for (;;) {
    if (pos >= buf.length) throw new Error('truncated varint');
    const b = buf[pos++];
    result |= BigInt(b & 0x7f) << shift;
    if ((b & 0x80) === 0) return [result, pos];
    shift += 7n;
  }
}
function fields(buf) {  // -> Map<number, Array<value>>; value: BigInt (varint/fixed64) or Buffer
  const out = new Map();
  let pos = 0;
  while (pos < buf.length) {
    let key; [key, pos] = readVarint(buf, pos);
    const no = Number(key >> 3n), wt = Number(key & 7n);
    let v;
    if (wt === 0) { [v, pos] = readVarint(buf, pos); }
    else if (wt === 1) { v = buf.readBigUInt64LE(pos); pos += 8; }
    else if (wt === 2) { let n; [n, pos] = readVarint(buf, pos); v = buf.subarray(pos, pos + Number(n)); pos += Number(n); }
    else if (wt === 5) { v = BigInt(buf.readUInt32LE(pos)); pos += 4; }
    else throw new Error(`unsupported wire type ${wt}`);
    if (!out.has(no)) out.set(no, []);
    out.get(no).push(v);
  }
  return out;
}
const one = (m, no) => (m.has(no) ? m.get(no)[0] : undefined);
function storeId(buf) {
  const m = fields(buf);
  const app = one(m, 3);
  return { kind: Number(one(m, 1) ?? 0n), recording_id: (one(m, 2) ?? Buffer.alloc(0)).toString(),
           application_id: app ? (one(fields(app), 1) ?? Buffer.alloc(0)).toString() : null };
}
function tuid(buf) {
  const m = fields(buf);
  return { time_ns: (one(m, 1) ?? null)?.toString(16), inc: (one(m, 2) ?? null)?.toString(16) };
}

// --- LZ4 raw block decoder (the format is tiny; app/rerun/README.md §4.3) ---
function lz4Block(src, size) {
  const dst = Buffer.alloc(size);
  let s = 0, d = 0;
  while (s < src.length) {
    const token = src[s++];
    let lit = token >> 4;
    if (lit === 15) { let b; do { b = src[s++]; lit += b; } while (b === 255); }
    src.copy(dst, d, s, s + lit); s += lit; d += lit;
    if (s >= src.length) break;
    const off = src[s] | (src[s + 1] << 8); s += 2;
    let len = token & 15;
    if (len === 15) { let b; do { b = src[s++]; len += b; } while (b === 255); }
    len += 4;
    for (let i = 0; i < len; i++, d++) dst[d] = dst[d - off];
  }
  if (d !== size) throw new Error(`LZ4 block gave ${d} bytes, expected ${size}`);
  return dst;
}

// --- Arrow values to plain JSON ---
function plain(v) {
  if (v === null || v === undefined) return null;
  if (typeof v === 'bigint') return Number(v);
  if (typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean') return v;
  if (v instanceof Uint8Array && v.BYTES_PER_ELEMENT === 1 && !(v instanceof Uint8ClampedArray)) return Array.from(v);
  if (ArrayBuffer.isView(v)) return Array.from(v, plain);
  if (typeof v.toArray === 'function' && typeof v.get === 'function') {
    const out = [];
    for (let i = 0; i < v.length; i++) out.push(plain(v.get(i)));
    return out;
  }
  if (Array.isArray(v)) return v.map(plain);
  if (typeof v.toJSON === 'function') return v.toJSON();
  return String(v);
}
function describeField(f) {
  return { name: f.name, type: String(f.type), nullable: f.nullable,
           metadata: Object.fromEntries(f.metadata), children: (f.type.children || []).map(describeField) };
}

const file = process.argv[2];
if (!file) fail('usage: rrd_decode.cjs FILE.rrd');
const buf = fs.readFileSync(file);
if (buf.length < 12 || buf.toString('latin1', 0, 4) !== 'RRF2') fail('not an RRD file (no RRF2 header)');
const result = { header: { version: [buf[4], buf[5], buf[6], buf[7]], compression: buf[8], serializer: buf[9] },
                 messages: [], footer: false };
let pos = 12;
try {
  while (pos < buf.length) {
    const kind = Number(buf.readBigUInt64LE(pos));
    const len = Number(buf.readBigUInt64LE(pos + 8));
    const payload = buf.subarray(pos + 16, pos + 16 + len);
    if (payload.length !== len) throw new Error(`truncated message at ${pos}`);
    pos += 16 + len;
    if (kind === 0) {
      const foot = buf.subarray(pos, pos + 32);
      if (foot.length !== 32 || foot.toString('latin1', 20, 28) !== 'RRF2FOOT') throw new Error('End without StreamFooter');
      result.footer = true; pos += 32;
      continue;
    }
    const m = fields(payload);
    if (kind === 1) {
      const info = fields(one(m, 2));
      const src = one(info, 5);
      result.messages.push({ kind: 'SetStoreInfo', row_id: tuid(one(m, 1)), store: storeId(one(info, 2)),
                             source_kind: src ? Number(one(fields(src), 1) ?? 0n) : null });
    } else if (kind === 2) {
      const compression = Number(one(m, 2) ?? 0n);
      const size = Number(one(m, 3) ?? 0n);
      if (Number(one(m, 4) ?? 0n) !== 1) throw new Error('ArrowMsg encoding is not ARROW_IPC');
      let ipc = one(m, 5) ?? Buffer.alloc(0);
      if (compression === 2) ipc = lz4Block(ipc, size);
      else if (ipc.length !== size) throw new Error(`uncompressed_size ${size} != payload ${ipc.length}`);
      // Copy into an aligned buffer, as a reader gets it off the network.
      const table = arrow.tableFromIPC(new Uint8Array(ipc));
      const md = table.schema.metadata;
      const columns = {};
      for (const f of table.schema.fields) columns[f.name] = plain(table.getChild(f.name));
      result.messages.push({ kind: 'ArrowMsg', store: storeId(one(m, 1)), compression,
        chunk_id: m.has(6) ? tuid(one(m, 6)) : null, is_static: m.has(7) ? one(m, 7) !== 0n : null,
        chunk: { entity_path: md.get('rerun:entity_path') ?? null, chunk_id: md.get('rerun:id') ?? null,
                 sorbet_version: md.get('sorbet:version') ?? null, num_rows: table.numRows,
                 fields: table.schema.fields.map(describeField), columns } });
    } else if (kind === 3) {
      result.messages.push({ kind: 'BlueprintActivationCommand', store: storeId(one(m, 1)),
                             make_active: one(m, 2) === 1n, make_default: one(m, 3) === 1n });
    } else {
      throw new Error(`unknown message kind ${kind} at ${pos - 16 - len}`);
    }
  }
} catch (e) {
  fail(`${file}: ${e.message}`);
}
process.stdout.write(JSON.stringify(result) + '\n');
