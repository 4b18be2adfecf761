// Errors inside the core are exceptions carrying a code the C API maps 1:1 to
// LTNError; they never cross the C boundary (capi/ catches every one).
#pragma once
#include <stdexcept>
#include <string>

namespace lantern {

enum class ErrorCode : int {
  None = 0,
  Unknown = 1,
  InvalidArgument = 2,
  InvalidOperation = 3,
  OutOfMemory = 4,
  UnsupportedFeature = 5,
  Io = 6,
  InvalidScene = 7,
  Cancelled = 8,
  UnknownParameter = 9,
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

// Warnings go to a sink the host chose (the C API routes them to the device's
// log callback); the core never prints.
using WarningSink = void (*)(void* user, const char* message);
struct Warnings {
  WarningSink sink = nullptr;
  void* user = nullptr;
  void warn(const std::string& message) const {
    if (sink) sink(user, message.c_str());
  }
};

}  // namespace lantern
