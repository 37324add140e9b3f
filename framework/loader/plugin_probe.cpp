#include "loader/plugin_probe.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <system_error>
#include <tuple>

#include "foresight/manifest.hpp"

namespace foresight {
namespace {

using Clock = std::chrono::steady_clock;
using FileIdentity = std::tuple<dev_t, ino_t, off_t, std::int64_t>;

constexpr std::size_t kStderrTail = 300;  ///< bytes of what a dying library printed, kept
constexpr int kPollMilliseconds = 100;

std::map<FileIdentity, std::string>& verdict_cache() {
  static std::map<FileIdentity, std::string> cache;
  return cache;
}

bool identity_of(const std::string& path, FileIdentity& identity) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return false;
  identity = {
      status.st_dev, status.st_ino, status.st_size,
      static_cast<std::int64_t>(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec};
  return true;
}

void write_line(int fd, std::size_t index) {
  const std::string line = std::to_string(index) + "\n";
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(0);  // the parent is gone
    written += static_cast<std::size_t>(n);
  }
}

/// The child: open paths[first..] in turn, reporting each one done; the parent sees which one it
/// died on. It runs the libraries' initialisers and manifest functions and nothing else.
[[noreturn]] void probe_in_child(const std::vector<std::string>& paths, std::size_t first,
                                 int report_fd, int stderr_fd, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);  // the parent died before prctl took effect
  // The kernel's own end for a fatal signal, not a handler's (the crash guard, a sanitizer's
  // report and exit): the parent names the signal.
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(signal, SIG_DFL);
  ::dup2(stderr_fd, STDERR_FILENO);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDOUT_FILENO);
  for (std::size_t i = first; i < paths.size(); ++i) {
    if (void* handle = ::dlopen(paths[i].c_str(), RTLD_LAZY | RTLD_LOCAL)) {
      if (void* symbol = ::dlsym(handle, kManifestSymbol))
        (void)reinterpret_cast<ManifestFunction*>(symbol)();
    }
    write_line(report_fd, i);
  }
  ::_exit(0);
}

/// Reads what is there; false at end of file.
bool read_some(int fd, std::string& into) {
  char buffer[4096];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) return false;
  into.append(buffer, static_cast<std::size_t>(n));
  return true;
}

std::string printed(std::string tail) {
  if (tail.size() > kStderrTail) tail.erase(0, tail.size() - kStderrTail);
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  for (char& c : tail)
    if (c == '\n') c = ' ';
  return tail.empty() ? std::string() : "; it printed: " + tail;
}

struct ChildEnd {
  std::size_t done = 0;  ///< libraries the child finished, counting from its first
  int status = 0;
  bool hung = false;
  std::string stderr_of_current;  ///< what it printed since the last library it finished
};

/// Runs one child over paths[first..] until it ends, and says how far it got; `on_opened(k)` is
/// called for each library k the child has opened, while it goes on with the next ones.
ChildEnd run_child(const std::vector<std::string>& paths, std::size_t first,
                   const std::function<void(std::size_t)>& on_opened) {
  int report[2];
  int errors[2];
  if (::pipe(report) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  if (::pipe(errors) != 0) {
    ::close(report[0]);
    ::close(report[1]);
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {report[0], report[1], errors[0], errors[1]}) ::close(fd);
    throw std::system_error(errno, std::generic_category(), "fork");
  }
  if (pid == 0) {
    ::close(report[0]);
    ::close(errors[0]);
    probe_in_child(paths, first, report[1], errors[1], parent);
  }
  ::close(report[1]);
  ::close(errors[1]);
  ChildEnd end;
  std::string lines;
  int stderr_fd = errors[0];
  auto last_progress = Clock::now();
  for (;;) {
    pollfd fds[2] = {{report[0], POLLIN, 0}, {stderr_fd, POLLIN, 0}};
    if (::poll(fds, stderr_fd >= 0 ? 2 : 1, kPollMilliseconds) < 0 && errno != EINTR) break;
    if (stderr_fd >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0 &&
        !read_some(stderr_fd, end.stderr_of_current)) {
      ::close(stderr_fd);
      stderr_fd = -1;
    }
    bool ended = false;
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) ended = !read_some(report[0], lines);
    for (std::size_t newline; (newline = lines.find('\n')) != std::string::npos;) {
      lines.erase(0, newline + 1);
      end.stderr_of_current.clear();
      on_opened(first + end.done++);
      last_progress = Clock::now();  // the caller's time in on_opened is not the child's
    }
    if (ended) break;
    if (std::chrono::duration<double>(Clock::now() - last_progress).count() > kProbeSeconds) {
      ::kill(pid, SIGKILL);
      end.hung = true;
      break;
    }
  }
  if (stderr_fd >= 0) {
    while (read_some(stderr_fd, end.stderr_of_current)) {
    }
    ::close(stderr_fd);
  }
  ::close(report[0]);
  while (::waitpid(pid, &end.status, 0) < 0 && errno == EINTR) {
  }
  return end;
}

std::string what_happened(const ChildEnd& end) {
  if (end.hung)
    return "did not finish opening within " + std::to_string(static_cast<int>(kProbeSeconds)) +
           " s (a static initialiser or its manifest function hangs)";
  if (WIFSIGNALED(end.status)) {
    const int signal = WTERMSIG(end.status);
    const char* name = ::strsignal(signal);
    return "crashed while being opened (signal " + std::to_string(signal) + ", " +
           (name != nullptr ? name : "unknown") +
           ") in a static initialiser or its manifest function";
  }
  return "ended the process with exit code " + std::to_string(WEXITSTATUS(end.status)) +
         " while being opened (a static initialiser or its manifest function exits)";
}

}  // namespace

void probe_libraries(const std::vector<std::string>& paths, const ProbeVerdict& on_verdict) {
  // Each library's verdict, once known: from the cache, or from the child as it gets through them.
  std::vector<std::optional<std::string>> verdicts(paths.size());
  std::vector<std::string> to_probe;
  std::vector<std::size_t> positions;
  std::vector<FileIdentity> identities;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    FileIdentity identity;
    if (!identity_of(paths[i], identity)) {
      verdicts[i] = std::string();  // the registry reports a missing file
      continue;
    }
    const auto cached = verdict_cache().find(identity);
    if (cached != verdict_cache().end()) {
      verdicts[i] = cached->second;
      continue;
    }
    to_probe.push_back(paths[i]);
    positions.push_back(i);
    identities.push_back(identity);
  }
  std::size_t delivered = 0;
  const auto deliver_known = [&] {
    for (; delivered < paths.size() && verdicts[delivered]; ++delivered)
      on_verdict(delivered, *verdicts[delivered]);
  };
  const auto settle = [&](std::size_t k, const std::string& verdict) {
    verdict_cache()[identities[k]] = verdict;
    verdicts[positions[k]] = verdict;
    deliver_known();
  };
  deliver_known();
  for (std::size_t first = 0; first < to_probe.size();) {
    const ChildEnd end = run_child(to_probe, first, [&](std::size_t k) { settle(k, {}); });
    const std::size_t current = first + end.done;
    if (current >= to_probe.size()) break;  // every library opened (whatever came after)
    settle(current, what_happened(end) + printed(end.stderr_of_current));
    first = current + 1;
  }
  deliver_known();
}

}  // namespace foresight
