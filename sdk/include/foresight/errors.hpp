// The one exception type a plugin throws on purpose: its configuration cannot work.
//
// Expected run-time failures are statuses (PlanStatus, UpdateOutcome), not exceptions. A plugin's
// configure() throws ConfigurationError when its parameters are individually valid but cannot be
// used together or with this pipeline (a replay file that does not exist, an oracle without a
// simulated world). The host catches every exception at the plugin boundary and reports it with
// the plugin's name and instance; a ConfigurationError is reported as a configuration error.
#pragma once

#include <stdexcept>
#include <string>

namespace foresight {

// Default visibility: plugins are built with -fvisibility=hidden, and the host must recognise the
// type when it catches it at the boundary.
class __attribute__((visibility("default"))) ConfigurationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace foresight
