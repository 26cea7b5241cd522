// The machine's memory and disk space against a run's needs (machine_limits.hpp).
#include "core/machine_limits.hpp"

#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "core/case.hpp"

namespace freecool {
namespace {

// The value of the environment variable `name` (a byte count), if set.
bool bytes_from_environment(const char* name, std::uint64_t& bytes) {
  const char* text = std::getenv(name);
  if (!text || !*text) return false;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !(value >= 0.0))
    throw InputError(fmt::format("environment variable {} = '{}': expected a number of bytes",
                                 name, text));
  bytes = std::uint64_t(value);
  return true;
}

}  // namespace

std::uint64_t available_memory_bytes() {
  std::uint64_t bytes = 0;
  if (bytes_from_environment("FREECOOL_AVAILABLE_MEMORY_BYTES", bytes)) return bytes;
  std::ifstream meminfo("/proc/meminfo");
  std::string name;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (meminfo >> name >> kilobytes >> unit)
    if (name == "MemAvailable:") return kilobytes * 1024;
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : UINT64_MAX;
}

std::uint64_t free_disk_bytes(const std::filesystem::path& folder) {
  std::uint64_t bytes = 0;
  if (bytes_from_environment("FREECOOL_FREE_DISK_BYTES", bytes)) return bytes;
  struct statvfs status {};
  if (::statvfs(folder.c_str(), &status) != 0) return UINT64_MAX;  // found by the first write
  return std::uint64_t(status.f_bavail) * std::uint64_t(status.f_frsize);
}

std::string format_bytes(double bytes) {
  if (bytes < 1e3) return fmt::format("{:.0f} bytes", bytes);
  if (bytes < 1e6) return fmt::format("{:.3g} kB", bytes / 1e3);
  if (bytes < 1e9) return fmt::format("{:.3g} MB", bytes / 1e6);
  return fmt::format("{:.3g} GB", bytes / 1e9);
}

void require_memory(std::string_view key, std::string_view value, double needed) {
  const auto available = available_memory_bytes();
  if (needed <= double(available)) return;
  throw InputError(fmt::format("key '{}' = {}: the run needs about {} of memory, and this "
                               "machine has {} available (MemAvailable); give a smaller {}",
                               key, value, format_bytes(needed), format_bytes(double(available)),
                               key));
}

void require_disk_space(const std::filesystem::path& folder, double needed,
                        std::string_view what) {
  const auto free = free_disk_bytes(folder);
  if (needed <= double(free)) return;
  throw InputError(fmt::format("the output folder {} has {} free, and {} needs about {}: free "
                               "space there or choose another --out",
                               folder.string(), format_bytes(double(free)), what,
                               format_bytes(needed)));
}

}  // namespace freecool
