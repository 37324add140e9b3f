// Test-only: running examples/crazyswarm/bridge.py on the fake pycrazyswarm of
// tests/crazyswarm/fake_pycrazyswarm, and reading back what it was asked to do.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "crazyswarm_test_support.hpp"

namespace foresight::bridge_testing {

const char* const kPython = "/usr/bin/python3";

struct BridgeRun {
  int status = -1;                                 ///< the bridge's exit status
  std::string output;                              ///< stdout and stderr
  nlohmann::json calls = nlohmann::json::array();  ///< what the fake pycrazyswarm was asked
  std::vector<nlohmann::json> of(const std::string& call) const {
    std::vector<nlohmann::json> found;
    for (const nlohmann::json& c : calls)
      if (c["call"] == call) found.push_back(c);
    return found;
  }
};

/// The shell command that runs bridge.py with `arguments` on the fake pycrazyswarm, with
/// `swarm_file` as the swarm file, recording the calls into `log`; at most 120 s.
inline std::string bridge_command(const std::string& arguments,
                                  const std::filesystem::path& swarm_file,
                                  const std::filesystem::path& log) {
  return "cd '" FORESIGHT_SOURCE_DIR
         "/tests/crazyswarm/fake_pycrazyswarm' && "
         "PYTHONPATH=. FAKE_CRAZYSWARM_YAML='" +
         swarm_file.string() + "' FAKE_CRAZYSWARM_LOG='" + log.string() + "' timeout 120 " +
         kPython + " -B -u '" FORESIGHT_SOURCE_DIR "/examples/crazyswarm/bridge.py' " + arguments +
         " 2>&1";
}

/// Reads `pipe` to its end, then closes it into `run`.
inline void finish(std::FILE* pipe, BridgeRun& run, const std::filesystem::path& log) {
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (std::filesystem::exists(log))
    run.calls = nlohmann::json::parse(crazyswarm::testing::read_text(log));
}

inline BridgeRun run_bridge(const std::string& arguments, const std::filesystem::path& swarm_file,
                            const std::filesystem::path& scratch) {
  const std::filesystem::path log = scratch / "calls.json";
  std::filesystem::remove(log);
  BridgeRun run;
  std::FILE* pipe = popen(bridge_command(arguments, swarm_file, log).c_str(), "r");
  if (pipe == nullptr) return run;
  finish(pipe, run, log);
  return run;
}

}  // namespace foresight::bridge_testing
