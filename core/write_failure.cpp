// Failed output of a run (see write_failure.hpp).
#include "core/write_failure.hpp"

#include <fmt/format.h>

#include <vector>

namespace freecool {
namespace {

thread_local std::string first_failure;  // of the capture alive, empty if none

herr_t innermost(unsigned position, const H5E_error2_t* entry, void* data) {
  if (position == 0 && entry->desc) *static_cast<std::string*>(data) = entry->desc;
  return 0;
}

herr_t record_failure(hid_t stack, void*) {
  if (!first_failure.empty()) return 0;
  std::string message;
  H5Ewalk2(stack, H5E_WALK_UPWARD, innermost, &message);
  // The file driver's message: "... errno = 28, error message = 'No space left on device', ...".
  const std::string key = "error message = '";
  if (const auto at = message.find(key); at != std::string::npos) {
    const auto end = message.find('\'', at + key.size());
    message = message.substr(at + key.size(), end - at - key.size());
  }
  first_failure = message.empty() ? "HDF5 error" : message;
  return 0;
}

}  // namespace

WriteErrorCapture::WriteErrorCapture() {
  first_failure.clear();
  H5E_auto2_t old = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old, &old_data_);
  old_function_ = reinterpret_cast<void*>(old);
  H5Eset_auto2(H5E_DEFAULT, record_failure, nullptr);
}

WriteErrorCapture::~WriteErrorCapture() {
  H5Eset_auto2(H5E_DEFAULT, reinterpret_cast<H5E_auto2_t>(old_function_), old_data_);
}

WriteError WriteErrorCapture::error(const std::filesystem::path& file,
                                    const std::exception& cause) const {
  // Without an HDF5 failure the cause names the OS error itself (core/h5.cpp's own writes);
  // errno is no evidence by then.
  if (first_failure.empty())
    return WriteError(fmt::format("writing {} failed: {}", file.string(), cause.what()));
  return WriteError(fmt::format("writing {} failed: {} ({})", file.string(), first_failure,
                                cause.what()));
}

void keep_open_until_exit(h5::File&& file) {
  static auto* kept = new std::vector<h5::File>;  // never destroyed: closed by HDF5 at exit
  kept->push_back(std::move(file));
}

}  // namespace freecool
