// What the machine can give a run, checked at load so that a run too large for it is refused
// before any work: the memory available (MemAvailable of /proc/meminfo) and the free space of
// an output folder (statvfs). FREECOOL_AVAILABLE_MEMORY_BYTES and FREECOOL_FREE_DISK_BYTES
// stand in for them (tests, or a share of a node smaller than what the kernel reports).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace freecool {

// Bytes of memory a new run can use without swapping.
std::uint64_t available_memory_bytes();

// Bytes an unprivileged process can still write below `folder` (an existing folder).
std::uint64_t free_disk_bytes(const std::filesystem::path& folder);

// "1.5 GB": bytes in the unit that suits them (SI prefixes).
std::string format_bytes(double bytes);

// Throws InputError naming `key` = `value`, the estimate and the available memory when the
// estimated `needed` bytes exceed it.
void require_memory(std::string_view key, std::string_view value, double needed);

// Throws InputError naming the folder, its free space and `needed` (what: "the first
// checkpoint") when they do not fit.
void require_disk_space(const std::filesystem::path& folder, double needed, std::string_view what);

}  // namespace freecool
