// Reads an episode's MCAP file with the format's reference reader (@mcap/core) through its
// summary and indexes, and checks it against the episode directory it came from:
//   node mcap_check.js FILE.mcap EPISODE_DIR zstd|none
// Every CRC is checked (the summary's and each chunk's by the reader, the data section's
// here); per-channel counts equal trajectories.csv (per robot) and messages.jsonl; poses and
// protocol records equal those files' rows; a seek through the index returns the later
// messages only. Exit 0 when all holds, 1 with the reasons printed.
'use strict';
const fs = require('fs');
const path = require('path');
const { McapIndexedReader } = require('@mcap/core');
const { crc32 } = require('@foxglove/crc');
const fzstd = require('fzstd');

const [file, dir, compression] = process.argv.slice(2);
const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); };

function canonical(o) {  // JSON with sorted keys
  if (Array.isArray(o)) return '[' + o.map(canonical).join(',') + ']';
  if (o && typeof o === 'object') return '{' + Object.keys(o).sort().map((k) => JSON.stringify(k) + ':' + canonical(o[k])).join(',') + '}';
  return JSON.stringify(o);
}

async function main() {
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(length)),
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: { zstd: (buf, size) => fzstd.decompress(buf, new Uint8Array(Number(size))) },
  });
  // The data section's CRC: everything before the Data End record (13 bytes before the summary).
  const dataEnd = Number(reader.footer.summaryStart) - 13;
  check(bytes[dataEnd] === 0x0f, 'no Data End record (opcode 0x0f) before the summary');
  check(reader.dataSectionCrc === crc32(new Uint8Array(bytes.buffer, bytes.byteOffset, dataEnd)),
        'data section CRC mismatch');
  check(reader.chunkIndexes.length > 0, 'no chunk indexes');
  for (const c of reader.chunkIndexes) {
    check(c.compression === (compression === 'none' ? '' : 'zstd'), `chunk compression '${c.compression}'`);
    check(c.messageIndexOffsets.size > 0, 'a chunk without message indexes');
  }
  check(reader.statistics !== undefined, 'no statistics record');
  const topicOf = new Map();
  for (const [id, ch] of reader.channelsById) {
    topicOf.set(id, ch.topic);
    check(ch.messageEncoding === 'json', `${ch.topic}: encoding ${ch.messageEncoding}`);
    const s = reader.schemasById.get(ch.schemaId);
    check(s && s.encoding === 'jsonschema', `${ch.topic}: schema encoding`);
    JSON.parse(new TextDecoder().decode(s.data));
  }
  const schemaOf = (topic) => {
    for (const ch of reader.channelsById.values()) if (ch.topic === topic) return reader.schemasById.get(ch.schemaId).name;
    return null;
  };
  check(schemaOf('/robots/r0/pose') === 'foxglove.PoseInFrame', 'pose schema');
  check(schemaOf('/scene') === 'foxglove.SceneUpdate', 'scene schema');
  check(schemaOf('/log') === 'foxglove.Log', 'log schema');

  // Every message, through the chunk indexes (chunk CRCs checked by the reader).
  const counts = {}, poses = {}, protocol = [];
  let last = -1n, n = 0;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const topic = topicOf.get(m.channelId);
    counts[topic] = (counts[topic] || 0) + 1;
    check(m.logTime >= last, 'messages out of log-time order');
    last = m.logTime; ++n;
    const o = JSON.parse(new TextDecoder().decode(m.data));
    const pm = /^\/robots\/r(\d+)\/pose$/.exec(topic);
    if (pm) (poses[pm[1]] = poses[pm[1]] || []).push(o);
    if (topic === '/protocol') protocol.push(canonical(o));
  }
  check(BigInt(n) === reader.statistics.messageCount, 'statistics message count');
  for (const [id, c] of reader.statistics.channelMessageCounts) {
    check(Number(c) === (counts[topicOf.get(id)] || 0), `statistics count of ${topicOf.get(id)}`);
  }

  // Against the episode's files.
  const rows = fs.readFileSync(path.join(dir, 'trajectories.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
  const perRobot = {};
  for (const r of rows) (perRobot[r[1]] = perRobot[r[1]] || []).push(r);
  for (const [robot, rs] of Object.entries(perRobot)) {
    check(counts[`/robots/r${robot}/pose`] === rs.length, `r${robot} pose count ${counts[`/robots/r${robot}/pose`]} != ${rs.length}`);
    check(counts[`/robots/r${robot}/odometry`] === rs.length, `r${robot} odometry count`);
    rs.forEach((r, k) => {
      const p = poses[robot][k], q = p.pose.orientation;
      const yaw = 2 * Math.atan2(q.z, q.w);
      const dyaw = Math.abs(Math.atan2(Math.sin(yaw - r[4]), Math.cos(yaw - r[4])));
      const t = p.timestamp.sec + p.timestamp.nsec * 1e-9;
      if (Math.abs(t - r[0]) > 1e-6 || p.pose.position.x !== r[2] || p.pose.position.y !== r[3] || dyaw > 1e-9) {
        check(false, `r${robot} pose ${k} differs from trajectories.csv`);
      }
    });
  }
  const lines = fs.readFileSync(path.join(dir, 'messages.jsonl'), 'utf8').split('\n').filter((l) => l.length > 0);
  check((counts['/protocol'] || 0) === lines.length, `protocol count ${counts['/protocol']} != messages.jsonl ${lines.length}`);
  const want = lines.map((l) => canonical(JSON.parse(l))).sort(), got = protocol.slice().sort();
  check(want.length === got.length && want.every((w, k) => w === got[k]), 'protocol records differ from messages.jsonl');

  // A seek through the index: from the middle of the run on, only later messages.
  const mid = (reader.statistics.messageStartTime + reader.statistics.messageEndTime) / 2n;
  let later = 0, early = 0;
  for await (const m of reader.readMessages({ startTime: mid })) { if (m.logTime < mid) ++early; else ++later; }
  check(early === 0 && later > 0 && later < n, `seek to ${mid} ns: ${early} earlier, ${later} later of ${n}`);

  console.log(JSON.stringify({ messages: n, chunks: reader.chunkIndexes.length, counts }));
  if (failures.length) { console.error('MCAP check failed:\n  ' + failures.join('\n  ')); process.exit(1); }
}

main().catch((e) => { console.error('MCAP check failed: ' + (e && e.stack || e)); process.exit(1); });
