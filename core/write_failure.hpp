// Output that fails during a run (a full disk, a vanished folder), for the particles and the
// hydro alike: the failure becomes a WriteError naming the file, the OS error (from HDF5's
// error stack, or the failed call's own message) and the call, and an HDF5 file whose writes
// failed stays open until exit instead of being closed.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/h5.hpp"

namespace freecool {

// A write of a run's output failed (full disk, ...): the message names the file, the OS error
// and the call; the last checkpoint is kept (exit 1). HDF5 1.10 may crash in its own at-exit
// clean-up of the failed file, so a program should end without it (std::_Exit).
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// While alive, records the innermost message of the first failing HDF5 call (where HDF5's
// file driver puts the OS error, e.g. "No space left on device").
class WriteErrorCapture {
 public:
  WriteErrorCapture();
  ~WriteErrorCapture();
  WriteErrorCapture(const WriteErrorCapture&) = delete;
  WriteErrorCapture& operator=(const WriteErrorCapture&) = delete;
  // "writing FILE failed: OS error (HDF5 call)", or "writing FILE failed: cause" when no HDF5
  // call failed (the cause names the OS error, as core/h5.cpp's own writes do).
  WriteError error(const std::filesystem::path& file, const std::exception& cause) const;

 private:
  void* old_function_ = nullptr;
  void* old_data_ = nullptr;
};

// Keeps `file` open until the program ends. HDF5 1.10 frees a file whose H5Fclose fails (a
// flush on a full disk) but keeps its id, and its own close of that id at exit then crashes;
// a file left open is closed once, at exit, and fails cleanly.
void keep_open_until_exit(h5::File&& file);

}  // namespace freecool
