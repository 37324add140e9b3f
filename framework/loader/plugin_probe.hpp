// The plugin probe: opens plugin libraries in a child process before the registry opens them, so
// that a library whose loading kills its process is reported instead of killing the program.
//
// Opening a shared library runs its static initialisers before dlopen() returns, that is before
// any manifest can be read and checked: a library in the search path that segfaults or aborts
// there would end `foresight plugins`, `validate` and every `run`, even when no pipeline uses it.
// probe_libraries() forks one child that opens each library in turn (dlopen with RTLD_NOW, then
// the manifest function; nothing else) and reports its progress through a pipe. A library during
// which the child dies of a signal, exits, or spends more than kProbeSeconds is a problem, named
// with what happened; a new child goes on with the libraries after it. The child dies with its
// parent (PR_SET_PDEATHSIG).
//
// The verdicts are cached by file identity (device, inode, size, modification time) for the life
// of the process, and delivered as they come, so the caller opens one library while the child
// opens the next: `foresight run` and every bench scan the plugins, and one process probes a
// library once however many registries scan it. A library the probe opened is opened again by
// the registry, which then checks its manifest as before (plugin_registry.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace foresight {

/// s one library may take to open in the probe before it is called hung.
inline constexpr double kProbeSeconds = 20.0;

/// The verdict on paths[index]: empty when opening it in a child process ended normally (it may
/// still fail to load; the registry says why), else why it is unusable, e.g. "crashed while
/// being opened (signal 11, Segmentation fault) ...".
using ProbeVerdict = std::function<void(std::size_t index, const std::string& verdict)>;

/// Calls `on_verdict` for each of `paths`, in order, as soon as its verdict is known: the caller
/// opens library k while the child goes on with k + 1, so the probe costs little more wall time
/// than the opening itself on a machine of two cores. Throws std::system_error when no child
/// process can be made.
void probe_libraries(const std::vector<std::string>& paths, const ProbeVerdict& on_verdict);

}  // namespace foresight
