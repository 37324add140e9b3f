#include "loader/crash_guard.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>
#include <memory>

namespace foresight {
namespace detail {
namespace {

constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr std::size_t kAlternateStackBytes = 1 << 16;

thread_local CrashFrame* t_innermost_frame = nullptr;

bool g_installed = false;
struct sigaction g_previous_action[NSIG];
alignas(16) char g_alternate_stack[kAlternateStackBytes];

/// "foresight: <who> crashed in <operation> (signal N)", kept from the first crash for a second
/// one outside any frame (the handler may only use async-signal-safe calls, hence no std::string).
char g_first_crash[768];
volatile std::sig_atomic_t g_first_crash_length = 0;

void append(std::size_t& length, const char* text) {
  for (; *text != '\0' && length + 1 < sizeof g_first_crash; ++text)
    g_first_crash[length++] = *text;
}

void append_number(std::size_t& length, int value) {
  char digits[12];
  int count = 0;
  do {
    digits[count++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value > 0 && count < 11);
  while (count > 0 && length + 1 < sizeof g_first_crash) g_first_crash[length++] = digits[--count];
}

void write_stderr(const char* text, std::size_t length) {
  while (length > 0) {
    const ssize_t written = ::write(STDERR_FILENO, text, length);
    if (written <= 0) return;
    text += written;
    length -= static_cast<std::size_t>(written);
  }
}

/// A fatal signal outside every frame: report an earlier plugin crash if there was one (the
/// program is dying while it saved the outputs after it), then let the signal take its previous
/// course.
void outside_any_frame(int signal, const siginfo_t* info) {
  if (g_first_crash_length > 0) {
    write_stderr(g_first_crash, static_cast<std::size_t>(g_first_crash_length));
    static const char kSecond[] = "; the program then crashed while saving the run's outputs\n";
    write_stderr(kSecond, sizeof kSecond - 1);
  }
  ::sigaction(signal, &g_previous_action[signal], nullptr);
  // A fault returns to the faulting instruction, which faults again under the previous action; a
  // signal that was sent (kill, raise, abort) is sent again.
  if (info == nullptr || info->si_code <= 0) ::raise(signal);
}

void on_fatal_signal(int signal, siginfo_t* info, void*) {
  CrashFrame* frame = t_innermost_frame;
  if (frame == nullptr) {
    outside_any_frame(signal, info);
    return;
  }
  on_fatal_signal_in_frame(*frame, signal);
}

void use_alternate_stack() {
  stack_t current{};
  if (::sigaltstack(nullptr, &current) == 0 && (current.ss_flags & SS_DISABLE) == 0)
    return;  // one is set already (a sanitizer's): keep it
  stack_t stack{};
  stack.ss_sp = g_alternate_stack;
  stack.ss_size = sizeof g_alternate_stack;
  ::sigaltstack(&stack, nullptr);
}

/// A host thread's alternate signal stack, switched off before its memory goes with the thread.
struct ThreadAlternateStack {
  std::unique_ptr<char[]> memory;
  ~ThreadAlternateStack() {
    if (!memory) return;
    stack_t off{};
    off.ss_flags = SS_DISABLE;
    ::sigaltstack(&off, nullptr);
  }
};

}  // namespace

void on_fatal_signal_in_frame(CrashFrame& frame, int signal) {
  frame.signal_ = signal;
  if (g_first_crash_length == 0) {
    std::size_t length = 0;
    append(length, "foresight: ");
    append(length, frame.who_.c_str());
    append(length, " crashed in ");
    append(length, frame.operation_);
    append(length, " (signal ");
    append_number(length, signal);
    append(length, ")");
    g_first_crash_length = static_cast<std::sig_atomic_t>(length);
  }
  siglongjmp(frame.jump, 1);
}

CrashFrame::CrashFrame(const std::string& who, const char* operation)
    : who_(who), operation_(operation), previous_(t_innermost_frame) {
  t_innermost_frame = this;
}

CrashFrame::~CrashFrame() { t_innermost_frame = previous_; }

void CrashFrame::throw_crash() const {
  const int signal = signal_;
  const char* name = ::strsignal(signal);
  throw PluginCrash(who_ + " crashed in " + operation_ + ": signal " + std::to_string(signal) +
                    " (" + (name != nullptr ? name : "unknown signal") + ")");
}

}  // namespace detail

void guard_this_thread() {
  thread_local detail::ThreadAlternateStack alternate;
  if (alternate.memory) return;
  stack_t current{};
  if (::sigaltstack(nullptr, &current) == 0 && (current.ss_flags & SS_DISABLE) == 0) return;
  alternate.memory = std::make_unique<char[]>(detail::kAlternateStackBytes);
  stack_t stack{};
  stack.ss_sp = alternate.memory.get();
  stack.ss_size = detail::kAlternateStackBytes;
  ::sigaltstack(&stack, nullptr);
}

void install_crash_guard() {
  if (detail::g_installed) return;
  detail::g_installed = true;
  detail::use_alternate_stack();
  struct sigaction action {};
  action.sa_sigaction = detail::on_fatal_signal;
  // SA_NODEFER: the jump back leaves the handler without restoring the signal mask, so the signal
  // must not be blocked while it runs (a second crash must be caught as the first was).
  action.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  for (const int signal : detail::kFatalSignals)
    ::sigaction(signal, &action, &detail::g_previous_action[signal]);
}

}  // namespace foresight
