// The crash guard: a fatal signal raised inside plugin code (a segfault in forecast(), an abort()
// from a solver's assertion) becomes a PluginCrash naming the plugin instance and the call, so
// that the host reports it and saves the run's log instead of dying without a word.
//
// install_crash_guard() installs handlers for SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT, on an
// alternate signal stack so that a plugin's stack overflow is caught too. call_plugin()
// (boundary.hpp) opens a CrashFrame around every call into a plugin; a fatal signal on the thread
// of the innermost open frame jumps back to it (siglongjmp) and call_plugin throws PluginCrash.
// Outside every frame (the host's own code, a plugin's own thread), or before the guard is
// installed, the signal takes its previous course: the program dies as it would have, or a
// sanitizer reports it.
//
// After a crash the process is suspect: the destructors of the frames in between did not run
// (what they held is leaked) and the plugin's state may be broken. The host therefore only
// reports the crash, lets its outputs save what they hold and ends the run, never calling the
// crashed plugin to plan again; `foresight` then leaves with _exit, running no static destructor
// or exit handler in that state. Should the saving crash too, outside any frame, the handler
// writes the first crash's report to stderr before the program dies, so the report is never lost.
// A second abort() in the same process is not caught (glibc's abort goes straight to the default
// action the second time), which only matters after the first crash, when the program is ending.
#pragma once

#include <csetjmp>
#include <csignal>
#include <stdexcept>
#include <string>

namespace foresight {

/// A plugin crashed: a fatal signal inside one of its calls. Deliberately not a PluginError: a
/// caller that tolerates a plugin's exception (a failed replan) must not go on after a crash.
class PluginCrash : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the handlers (once per process; later calls do nothing). Not thread-safe: call it at
/// start-up, before any thread is started.
void install_crash_guard();

/// Gives the calling thread its own alternate signal stack (once per thread), so that a plugin's
/// stack overflow on a thread the host started is caught as it is on the main thread. Every host
/// thread that calls plugins calls it first.
void guard_this_thread();

namespace detail {

/// One call into a plugin, open for as long as the call runs. Frames nest (a plugin call inside
/// another one's host code); the innermost open frame of a thread is the one a signal jumps to.
class CrashFrame {
 public:
  CrashFrame(const std::string& who, const char* operation);
  ~CrashFrame();
  CrashFrame(const CrashFrame&) = delete;
  CrashFrame& operator=(const CrashFrame&) = delete;

  /// Where a fatal signal returns to (sigsetjmp'ed by call_plugin, in its own frame).
  sigjmp_buf jump;

  /// After the jump: throws PluginCrash "<who> crashed in <operation>: signal N (name)".
  [[noreturn]] void throw_crash() const;

 private:
  friend void on_fatal_signal_in_frame(CrashFrame& frame, int signal);

  const std::string& who_;
  const char* operation_;
  CrashFrame* previous_;
  volatile std::sig_atomic_t signal_ = 0;
};

}  // namespace detail
}  // namespace foresight
