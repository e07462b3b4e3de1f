#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace pdbt::cli {
namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

struct sigaction previous_action {};

extern "C" void on_sigint(int) {
  if (interrupted.exchange(true)) _exit(130);
  static const char message[] =
      "\npdbt: interrupted; finishing with what is decided (Ctrl-C again to quit now)\n";
  [[maybe_unused]] ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
}

}  // namespace

InterruptScope::InterruptScope() {
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_action);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_action, nullptr);
}

const std::atomic<bool>* InterruptScope::flag() const {
  return &interrupted;
}

bool progress_wanted(bool asked) {
  return asked || isatty(STDERR_FILENO) == 1;
}

}  // namespace pdbt::cli
