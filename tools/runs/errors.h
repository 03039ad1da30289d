// pitch::runs errors: bad input to a run (files, options, run directories) and stops on request.
// Front ends map InputError to their usage error (the CLI: one line, exit code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace pitch::runs {

/// Bad input: a file, run directory or option that cannot be used. what() is one line that
/// names the file (and line or key path where known) and the reason.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by a training that stopped on a stop request after writing its checkpoint.
class Interrupted : public std::runtime_error {
 public:
  /// `reason` is the request's code (the CLI passes the signal number), `message` what the
  /// user is told.
  Interrupted(int reason, const std::string& message)
      : std::runtime_error(message), reason_(reason) {}
  /// The stop request's code.
  int signal() const { return reason_; }

 private:
  int reason_;
};

}  // namespace pitch::runs
