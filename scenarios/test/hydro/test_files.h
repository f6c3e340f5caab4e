#pragma once
// Test helpers: the project's database files and damaged copies of them in a scratch directory.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace liftsim::scenarios::hydro::testing {

inline std::string DataDir() {
  return LIFTSIM_HYDRO_DATA_DIR;
}
inline std::string BargeStem() {
  return DataDir() + "/iti_barge/barge";
}
inline std::string SupplyStem() {
  return DataDir() + "/supply_osv/supply";
}

// A .hst listing all 36 pairs: `entries` ("3 3 1.0\n...") first, the rest as zeros.
inline std::string FullHst(const std::string& entries) {
  std::string text = entries;
  for (int i = 1; i <= 6; ++i) {
    for (int j = 1; j <= 6; ++j) {
      const std::string pair = std::to_string(i) + " " + std::to_string(j) + " ";
      if (("\n" + entries).find("\n" + pair) == std::string::npos) text += pair + "0.0\n";
    }
  }
  return text;
}

// A fresh directory for the running test.
inline std::string ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "liftsim_hydro" /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteText(const std::string& path, const std::string& text) {
  // Unlink first: truncating and rewriting a file makes ext4 flush it (auto_da_alloc), which
  // turns thousands of rewrites into minutes.
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The file's lines without their terminators (the data files end lines with CRLF).
inline std::vector<std::string> ReadLines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(ReadText(path));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

inline void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines)
    text += l + "\r\n";
  WriteText(path, text);
}

// Copies `source` to `target` with `edit` applied to its lines (index 0 is line 1).
inline void DamagedCopy(const std::string& source, const std::string& target,
                        const std::function<void(std::vector<std::string>&)>& edit) {
  auto lines = ReadLines(source);
  edit(lines);
  WriteLines(target, lines);
}

// Copies every file `stem`.* into `dir` (keeping the base name); returns the new stem.
inline std::string CopyStem(const std::string& stem, const std::string& dir) {
  const std::filesystem::path s(stem);
  for (const auto& entry : std::filesystem::directory_iterator(s.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(s.filename().string() + ".", 0) == 0) {
      std::filesystem::copy_file(entry.path(), std::filesystem::path(dir) / name,
                                 std::filesystem::copy_options::overwrite_existing);
    }
  }
  return (std::filesystem::path(dir) / s.filename()).string();
}

}  // namespace liftsim::scenarios::hydro::testing
