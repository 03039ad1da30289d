// pitch CLI signals: SIGINT and SIGTERM ask a training to stop at the next episode boundary
// (checkpoint, then exit 130 / 143) instead of killing it mid-write.
#pragma once

#include <atomic>

namespace pitch::cli {

/// Exit code of a training stopped by signal `sig` (128 + sig: 130 SIGINT, 143 SIGTERM).
int exit_code_for_signal(int sig);

/// Installs SIGINT and SIGTERM handlers that store the signal number into the flag returned by
/// stop_signal() (the first signal wins; a second one of the same kind is also just recorded).
/// Idempotent.
void install_stop_handlers();

/// Restores the default SIGINT and SIGTERM dispositions.
void remove_stop_handlers();

/// The flag the handlers set: 0 until SIGINT or SIGTERM arrives, then the signal number.
std::atomic<int>& stop_signal();

}  // namespace pitch::cli
