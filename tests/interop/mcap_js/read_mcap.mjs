#!/usr/bin/env node
// Reads an MCAP file with Foxglove's @mcap/core, once through McapIndexedReader (summary, chunk
// and message indexes) and once through McapStreamReader (linear), and prints a JSON summary of
// each. This is liftsim's independent check that its MCAP files open in standard tooling.
//
// Usage: node read_mcap.mjs FILE
// Exit status: 0 when both readers succeed and agree with each other and with the Statistics
// record and the data section CRC; 1 (with the reason on stderr) otherwise.
import { readFile } from "node:fs/promises";

import { crc32 } from "@foxglove/crc";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";

const decompressHandlers = {
  zstd: (buffer, decompressedSize) => decompress(buffer, new Uint8Array(Number(decompressedSize))),
};

function fail(message) {
  throw new Error(message);
}

// BigInt timestamps go out as decimal strings so no precision is lost in JSON.
function describeChannels(channels, schemas) {
  return [...channels.values()]
    .sort((a, b) => a.id - b.id)
    .map((c) => {
      const schema = schemas.get(c.schemaId);
      return {
        id: c.id,
        topic: c.topic,
        messageEncoding: c.messageEncoding,
        schemaId: c.schemaId,
        schemaName: schema?.name ?? "",
        schemaEncoding: schema?.encoding ?? "",
        metadata: Object.fromEntries(c.metadata),
      };
    });
}

function countMessage(summary, topic, logTime) {
  summary.messageCounts[topic] = (summary.messageCounts[topic] ?? 0) + 1;
  summary.messageCount += 1;
  if (summary.startTime === undefined || logTime < summary.startTime) summary.startTime = logTime;
  if (summary.endTime === undefined || logTime > summary.endTime) summary.endTime = logTime;
}

function finish(summary) {
  summary.startTime = (summary.startTime ?? 0n).toString();
  summary.endTime = (summary.endTime ?? 0n).toString();
  return summary;
}

async function readIndexed(bytes) {
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, size) => {
      const start = Number(offset);
      const end = start + Number(size);
      if (end > bytes.byteLength) fail(`read past end of file (${start}+${size})`);
      return bytes.subarray(start, end);
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });

  // The data section CRC is not checked by @mcap/core itself; check it here, independently.
  let dataSectionCrcOk = null;
  if (reader.dataSectionCrc !== undefined) {
    const actual = crc32(bytes.subarray(0, Number(reader.dataEndOffset)));
    dataSectionCrcOk = actual === reader.dataSectionCrc;
    if (!dataSectionCrcOk) {
      fail(`data section CRC ${actual} != DataEnd's ${reader.dataSectionCrc}`);
    }
  }

  const summary = {
    profile: reader.header.profile,
    library: reader.header.library,
    channels: describeChannels(reader.channelsById, reader.schemasById),
    messageCounts: {},
    messageCount: 0,
    startTime: undefined,
    endTime: undefined,
    chunkCount: reader.chunkIndexes.length,
    compressions: [...new Set(reader.chunkIndexes.map((c) => c.compression))].sort(),
    metadata: [],
    attachments: [],
    statistics: null,
    dataSectionCrcOk,
  };
  let previousLogTime = -1n;
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    if (!channel) fail(`message on unknown channel ${message.channelId}`);
    if (message.logTime < previousLogTime) fail("indexed reader returned messages out of order");
    previousLogTime = message.logTime;
    countMessage(summary, channel.topic, message.logTime);
  }
  for await (const metadata of reader.readMetadata()) {
    summary.metadata.push({ name: metadata.name, metadata: Object.fromEntries(metadata.metadata) });
  }
  for await (const attachment of reader.readAttachments({ validateCrcs: true })) {
    summary.attachments.push({
      name: attachment.name,
      mediaType: attachment.mediaType,
      size: attachment.data.byteLength,
    });
  }
  const stats = reader.statistics;
  if (stats) {
    summary.statistics = {
      messageCount: Number(stats.messageCount),
      schemaCount: stats.schemaCount,
      channelCount: stats.channelCount,
      attachmentCount: stats.attachmentCount,
      metadataCount: stats.metadataCount,
      chunkCount: stats.chunkCount,
      messageStartTime: stats.messageStartTime.toString(),
      messageEndTime: stats.messageEndTime.toString(),
    };
    if (Number(stats.messageCount) !== summary.messageCount) {
      fail(`Statistics says ${stats.messageCount} messages, indexed reading gave ${summary.messageCount}`);
    }
    for (const [channelId, count] of stats.channelMessageCounts) {
      const topic = reader.channelsById.get(channelId)?.topic;
      if (Number(count) !== (summary.messageCounts[topic] ?? 0)) {
        fail(`Statistics says ${count} messages on channel ${channelId}, indexed reading disagrees`);
      }
    }
  }
  return finish(summary);
}

function readStream(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  // Feed in pieces, as a live stream would arrive.
  const piece = 64 * 1024;
  const channels = new Map();
  const schemas = new Map();
  const summary = {
    profile: undefined,
    library: undefined,
    channels: [],
    messageCounts: {},
    messageCount: 0,
    startTime: undefined,
    endTime: undefined,
    chunkCount: 0,
    metadata: [],
    attachments: [],
    recordCounts: {},
  };
  for (let at = 0; at < bytes.byteLength; at += piece) {
    reader.append(bytes.subarray(at, Math.min(at + piece, bytes.byteLength)));
    for (let record; (record = reader.nextRecord()); ) {
      summary.recordCounts[record.type] = (summary.recordCounts[record.type] ?? 0) + 1;
      switch (record.type) {
        case "Header":
          summary.profile = record.profile;
          summary.library = record.library;
          break;
        case "Schema":
          schemas.set(record.id, record);
          break;
        case "Channel":
          channels.set(record.id, record);
          break;
        case "Message":
          countMessage(summary, channels.get(record.channelId).topic, record.logTime);
          break;
        case "ChunkIndex":
          summary.chunkCount += 1;
          break;
        case "Metadata":
          summary.metadata.push({ name: record.name, metadata: Object.fromEntries(record.metadata) });
          break;
        case "Attachment":
          summary.attachments.push({
            name: record.name,
            mediaType: record.mediaType,
            size: record.data.byteLength,
          });
          break;
        default:
          break;
      }
    }
  }
  if (!reader.done()) fail("stream reader did not reach the footer and closing magic");
  summary.channels = describeChannels(channels, schemas);
  return finish(summary);
}

async function main() {
  const file = process.argv[2];
  if (!file) fail("usage: node read_mcap.mjs FILE");
  const bytes = new Uint8Array(await readFile(file));
  const indexed = await readIndexed(bytes);
  const stream = readStream(bytes);
  for (const key of ["messageCount", "startTime", "endTime", "chunkCount"]) {
    if (indexed[key] !== stream[key]) {
      fail(`indexed and stream readers disagree on ${key}: ${indexed[key]} vs ${stream[key]}`);
    }
  }
  if (JSON.stringify(indexed.messageCounts, Object.keys(indexed.messageCounts).sort()) !==
      JSON.stringify(stream.messageCounts, Object.keys(indexed.messageCounts).sort())) {
    fail("indexed and stream readers disagree on message counts per topic");
  }
  process.stdout.write(`${JSON.stringify({ file, indexed, stream }, null, 2)}\n`);
}

main().catch((error) => {
  process.stderr.write(`read_mcap.mjs: ${error?.stack ?? error}\n`);
  process.exit(1);
});
