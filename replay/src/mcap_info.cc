#include "liftsim/replay/mcap_info.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>

namespace liftsim::replay {
namespace {

std::string Seconds(uint64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%" PRIu64 ".%09" PRIu64, ns / 1000000000u, ns % 1000000000u);
  return text;
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items)
    out += (out.empty() ? "" : ", ") + item;
  return out;
}

// Compares the counts read from the messages with the Statistics record and chunk indexes.
void CrossCheck(const McapReader& reader, const McapScanResult& scan,
                const std::map<uint16_t, McapChannelInfo>& channels, McapInfo* info) {
  auto mismatch = [&](const std::string& what, uint64_t stated, uint64_t counted) {
    if (stated != counted) {
      info->warnings.push_back("Statistics " + what + " is " + std::to_string(stated) +
                               " but reading the file gives " + std::to_string(counted));
    }
  };
  if (reader.statistics()) {
    const McapStatistics& st = *reader.statistics();
    mismatch("message_count", st.message_count, info->message_count);
    mismatch("chunk_count", st.chunk_count, scan.chunk_count);
    mismatch("channel_count", st.channel_count, reader.channels().size());
    mismatch("schema_count", st.schema_count, reader.schemas().size());
    mismatch("metadata_count", st.metadata_count, info->metadata_names.size());
    mismatch("attachment_count", st.attachment_count, info->attachment_names.size());
    if (info->message_count > 0) {
      mismatch("message_start_time", st.message_start_time, info->start_time);
      mismatch("message_end_time", st.message_end_time, info->end_time);
    }
    if (!st.channel_message_counts.empty()) {
      for (const auto& [id, channel] : channels) {
        const auto it = st.channel_message_counts.find(id);
        mismatch("message count of channel " + std::to_string(id) + " ('" + channel.topic + "')",
                 it == st.channel_message_counts.end() ? 0 : it->second, channel.message_count);
      }
      for (const auto& [id, count] : st.channel_message_counts) {
        if (channels.count(id) == 0) {
          info->warnings.push_back("Statistics counts " + std::to_string(count) +
                                   " messages on channel " + std::to_string(id) +
                                   ", which has no Channel record");
        }
      }
    }
  }
  if (reader.summary_present() && reader.chunks().size() != scan.chunk_count) {
    info->warnings.push_back("the summary indexes " + std::to_string(reader.chunks().size()) +
                             " chunks but the data section holds " +
                             std::to_string(scan.chunk_count));
  }
}

}  // namespace

McapStatus ReadMcapInfo(const std::string& path, McapInfo* info) {
  *info = McapInfo{};
  info->path = path;
  McapReader reader;
  McapStatus status = reader.Open(path);
  info->file_size = reader.file_size();
  info->profile = reader.profile();
  info->library = reader.library();
  info->summary_present = reader.summary_present();
  for (const McapMetadata& m : reader.metadata())
    info->metadata_names.push_back(m.name);
  for (const McapAttachmentInfo& a : reader.attachments())
    info->attachment_names.push_back(a.name);
  if (!status.ok()) return status;

  std::map<uint16_t, McapChannelInfo> channels;
  const McapScanResult scan = reader.ForEachMessage([&](const McapMessageView& m) {
    McapChannelInfo& c = channels[m.channel_id];
    if (c.message_count == 0 || m.log_time < c.first_log_time) c.first_log_time = m.log_time;
    if (c.message_count == 0 || m.log_time > c.last_log_time) c.last_log_time = m.log_time;
    ++c.message_count;
    if (info->message_count == 0 || m.log_time < info->start_time) info->start_time = m.log_time;
    if (info->message_count == 0 || m.log_time > info->end_time) info->end_time = m.log_time;
    ++info->message_count;
  });

  // The scan may have found channels the summary lacked, so describe channels after it.
  for (const auto& [id, channel] : reader.channels()) {
    McapChannelInfo& c = channels[id];
    c.id = id;
    c.topic = channel.topic;
    c.message_encoding = channel.message_encoding;
    if (const auto it = reader.schemas().find(channel.schema_id); it != reader.schemas().end()) {
      c.schema_name = it->second.name;
      c.schema_encoding = it->second.encoding;
    }
  }
  for (const auto& [id, c] : channels)
    info->channels.push_back(c);
  info->chunk_count = scan.chunk_count;
  std::vector<std::string> compressions;
  for (const std::string& c : scan.compressions)
    compressions.push_back(c.empty() ? "none" : c);
  std::sort(compressions.begin(), compressions.end());
  info->compression = Join(compressions);
  info->truncated = reader.truncated();
  info->warnings = reader.warnings();
  if (!scan.status.ok()) return scan.status;
  CrossCheck(reader, scan, channels, info);
  return {};
}

std::string FormatInfoText(const McapInfo& info) {
  std::string out;
  auto line = [&](const std::string& key, const std::string& value) {
    out += key;
    out.append(key.size() < 13 ? 13 - key.size() : 1, ' ');
    out += value + "\n";
  };
  line("file:", info.path + " (" + std::to_string(info.file_size) + " bytes)");
  line("library:", info.library);
  line("profile:", info.profile.empty() ? "(none)" : info.profile);
  line("messages:", std::to_string(info.message_count));
  if (info.message_count > 0) {
    line("start:", Seconds(info.start_time) + " s");
    line("end:", Seconds(info.end_time) + " s");
    line("duration:", Seconds(info.end_time - info.start_time) + " s");
  }
  line("chunks:", std::to_string(info.chunk_count) +
                      (info.compression.empty() ? "" : " (" + info.compression + ")"));
  line("summary:", info.summary_present ? "present" : "missing (read by linear scan)");
  if (info.truncated) line("truncated:", "yes");

  // Channel table, columns sized to their widest cell.
  std::vector<std::vector<std::string>> rows = {
      {"id", "topic", "messages", "schema", "encoding", "first [s]", "last [s]"}};
  for (const McapChannelInfo& c : info.channels) {
    const std::string schema =
        c.schema_name.empty() ? "(none)" : c.schema_name + " [" + c.schema_encoding + "]";
    rows.push_back({std::to_string(c.id), c.topic, std::to_string(c.message_count), schema,
                    c.message_encoding, c.message_count ? Seconds(c.first_log_time) : "-",
                    c.message_count ? Seconds(c.last_log_time) : "-"});
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i)
      width[i] = std::max(width[i], row[i].size());
  }
  out += "channels:\n";
  for (const auto& row : rows) {
    std::string text;
    for (std::size_t i = 0; i < row.size(); ++i) {
      // Numbers right-aligned (id, messages, times), text left-aligned.
      const bool right = i == 0 || i == 2 || i >= 5;
      const std::string pad(width[i] - row[i].size(), ' ');
      text += "  " + (right ? pad + row[i] : row[i] + pad);
    }
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    out += text + "\n";
  }
  line("metadata:", info.metadata_names.empty() ? "(none)" : Join(info.metadata_names));
  line("attachments:", info.attachment_names.empty() ? "(none)" : Join(info.attachment_names));
  for (const std::string& w : info.warnings)
    out += "warning: " + w + "\n";
  return out;
}

nlohmann::json InfoToJson(const McapInfo& info) {
  nlohmann::json channels = nlohmann::json::array();
  for (const McapChannelInfo& c : info.channels) {
    channels.push_back({{"id", c.id},
                        {"topic", c.topic},
                        {"message_encoding", c.message_encoding},
                        {"schema_name", c.schema_name},
                        {"schema_encoding", c.schema_encoding},
                        {"message_count", c.message_count},
                        {"first_log_time_ns", c.first_log_time},
                        {"last_log_time_ns", c.last_log_time}});
  }
  return {{"path", info.path},
          {"file_size", info.file_size},
          {"profile", info.profile},
          {"library", info.library},
          {"message_count", info.message_count},
          {"start_time_ns", info.start_time},
          {"end_time_ns", info.end_time},
          {"chunk_count", info.chunk_count},
          {"compression", info.compression},
          {"summary_present", info.summary_present},
          {"truncated", info.truncated},
          {"channels", channels},
          {"metadata", info.metadata_names},
          {"attachments", info.attachment_names},
          {"warnings", info.warnings}};
}

}  // namespace liftsim::replay
