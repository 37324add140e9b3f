// The plugin boundary: every call into plugin code goes through call_plugin(), which turns any
// exception thrown by the plugin into a framework-owned one while the plugin's library is still
// loaded (the exception object's code lives in that library).
//
// PluginConfigurationError means the plugin refused its configuration (foresight::
// ConfigurationError); PluginError means it failed; PluginCrash (crash_guard.hpp) that it died of a
// fatal signal inside the call, once install_crash_guard() has been called. All three name the
// plugin, its instance and the operation.
#pragma once

#include <csetjmp>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/errors.hpp"
#include "loader/crash_guard.hpp"

namespace foresight {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PluginConfigurationError : public PluginError {
 public:
  using PluginError::PluginError;
};

/// Calls f(); `who` names the plugin (e.g. "predictor 'pof' (kf_cv)"), `operation` the call.
template <typename F>
decltype(auto) call_plugin(const std::string& who, const char* operation, F&& f) {
  detail::CrashFrame frame(who, operation);
  if (sigsetjmp(frame.jump, 0) != 0) frame.throw_crash();
  try {
    return std::forward<F>(f)();
  } catch (const PluginCrash&) {
    throw;  // from a plugin call nested in this one: a crash stays a crash
  } catch (const ConfigurationError& error) {
    throw PluginConfigurationError(who + " refused its configuration: " + error.what());
  } catch (const std::exception& error) {
    throw PluginError(who + " failed in " + operation + ": " + error.what());
  } catch (...) {
    throw PluginError(who + " failed in " + operation + " with a non-standard exception");
  }
}

}  // namespace foresight
