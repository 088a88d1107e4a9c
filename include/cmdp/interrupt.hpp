#pragma once
// SIGINT and SIGTERM as a stop request instead of sudden death, for long builds that save as they
// go: the first signal sets the flag (and restores the default action, so a second one kills).
#include <atomic>

namespace cmdp {

void install_stop_handlers();
const std::atomic<bool>& stop_requested();
// The signal that requested the stop (0 if none); exit status 128 + signal is the convention.
int stop_signal();

}  // namespace cmdp
