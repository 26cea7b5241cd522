// Checkpoint files sealed with a checksum: a format line, the payload's length and its
// CRC-32C (core/crc32c.hpp), then the payload. Opening one checks all three before anything is
// parsed, so a truncated, garbled or foreign file is refused instead of resumed from.
#pragma once

#include <fmt/core.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "core/case.hpp"
#include "core/crc32c.hpp"

namespace freecool::particles {

inline std::string seal_checkpoint(std::string_view format, const std::string& payload) {
  std::string file(format);
  const std::uint64_t size = payload.size();
  const std::uint32_t checksum = crc32c(payload);
  file.append(reinterpret_cast<const char*>(&size), sizeof size);
  file.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  file.append(payload);
  return file;
}

// The format line of `bytes` when it is `format` with another version ("... v4" for
// "... v5\n"), else "".
inline std::string other_version(std::string_view bytes, std::string_view format) {
  const auto stem = format.substr(0, format.rfind(' ') + 1);
  const auto end = bytes.find('\n');
  if (bytes.substr(0, stem.size()) != stem || end == std::string_view::npos || end > 80) return {};
  return std::string(bytes.substr(0, end));
}

// Throws the InputError for a file that does not start with `format`: another version of it
// (a checkpoint written by another freecool), or not a checkpoint of this kind at all.
[[noreturn]] inline void refuse_format(const std::filesystem::path& path, std::string_view bytes,
                                       std::string_view format, std::string_view what) {
  const auto expected = format.substr(0, format.size() - 1);
  if (const auto older = other_version(bytes, format); !older.empty())
    throw InputError(fmt::format("{}: '{}' is a checkpoint of another format ('{}'; this build "
                                 "reads '{}' only): run without {} to start again", what,
                                 path.string(), older, expected, what));
  throw InputError(fmt::format("{}: '{}' is not a freecool checkpoint of this format ({}, "
                               "expected '{}')", what, path.string(),
                               bytes.empty() ? "empty file" : "other header", expected));
}

// The payload of the checkpoint at `path`; throws InputError naming the file (what = e.g.
// "--resume") when it is missing, unreadable, of another format, truncated or corrupt.
inline std::string open_checkpoint(const std::filesystem::path& path, std::string_view format,
                                   std::string_view what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const auto status = fs::status(path, error);
  if (!fs::exists(status))
    throw InputError(fmt::format("{}: no checkpoint '{}' (run without {} first)", what,
                                 path.string(), what));
  if (!fs::is_regular_file(status))
    throw InputError(fmt::format("{}: the checkpoint '{}' is not a regular file", what,
                                 path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: cannot read the checkpoint '{}': {}", what, path.string(),
                                 std::strerror(errno)));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header = format.size() + sizeof(std::uint64_t) + sizeof(std::uint32_t);
  if (bytes.size() < format.size() || std::string_view(bytes).substr(0, format.size()) != format)
    refuse_format(path, bytes, format, what);
  std::uint64_t size = 0;
  std::uint32_t stored = 0;
  if (bytes.size() >= header) {
    std::memcpy(&size, bytes.data() + format.size(), sizeof size);
    std::memcpy(&stored, bytes.data() + format.size() + sizeof size, sizeof stored);
  }
  if (bytes.size() < header || size != bytes.size() - header)
    throw InputError(fmt::format("{}: corrupt checkpoint {} (truncated or extended: {} bytes, "
                                 "its header records {} + {})", what, path.string(),
                                 bytes.size(), header, size));
  std::string payload = bytes.substr(header);
  const std::uint32_t computed = crc32c(payload);
  if (computed != stored)
    throw InputError(fmt::format("{}: corrupt checkpoint {} (checksum {:08x}, its header "
                                 "records {:08x})", what, path.string(), computed, stored));
  return payload;
}

}  // namespace freecool::particles
