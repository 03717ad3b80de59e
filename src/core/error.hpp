#pragma once
// Typed errors. Bad user input (scene files, rasters, command-line values) is an InputError that
// names the file, key or pixel and what was expected; the command line turns it into one message
// and exit code 2. Anything else that fails at run time (no GL context, a disk that is full) is a
// RuntimeFailure (exit code 1); a run stopped by SIGINT or SIGTERM is Interrupted (128 + the
// signal). Broken internal contracts are ContractError (see check.hpp).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace littoral {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scene file value that is malformed, unknown, out of range or points to a missing file.
class SceneError : public InputError {
 public:
  SceneError(std::filesystem::path file, int line, std::string key, std::string message)
      : InputError(format(file, line, message)),
        file_(std::move(file)), line_(line), key_(std::move(key)) {}

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::filesystem::path& file, int line, const std::string& msg) {
    return file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + msg;
  }
  std::filesystem::path file_;
  int line_;
  std::string key_;
};

// A data file (raster, mesh) that cannot be read or does not hold what is expected.
class DataError : public InputError {
 public:
  DataError(const std::filesystem::path& file, const std::string& message)
      : InputError(file.string() + ": " + message), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// A failure of the machine or environment rather than of the input.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run stopped by a signal (SIGINT, SIGTERM) after finishing what it had in hand; the command
// line exits with 128 + the signal's number, as a shell reports a process the signal killed.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace littoral
