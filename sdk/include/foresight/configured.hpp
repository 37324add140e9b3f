// Configured<T>: plugin state that exists only between two lifecycle calls (plugin.hpp), and the
// one check that a call needing it came at the right point of the lifecycle.
//
// Most plugins hold what configure() built (their options, a replanner) until cleanup(); some hold
// what activate() opened (a socket) until deactivate(). A call that needs it outside that window
// (plan() before configure(), poll() after cleanup()) is a programming error of the host or of a
// test, and in() reports it as std::logic_error naming the plugin, the call and the lifecycle call
// it needs, instead of dereferencing nothing:
//
//   Configured<KfCvOptions> options_{"kf_cv"};
//   void configure(...) override { options_ = kf_cv_options(params); }
//   void cleanup() override { options_.reset(); }
//   ... const KfCvOptions& options = options_.in("create_filter()");
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace foresight {

/// Which window of the lifecycle a Configured value lives in.
enum class LifecycleWindow {
  configured,  ///< from configure() to cleanup()
  active,      ///< from activate() to deactivate()
};

template <typename T>
class Configured {
 public:
  /// `plugin` names the plugin in messages.
  explicit Configured(const char* plugin, LifecycleWindow window = LifecycleWindow::configured)
      : plugin_(plugin), window_(window) {}

  Configured& operator=(T value) {
    value_ = std::move(value);
    return *this;
  }
  /// Builds the value in place (for types that cannot be moved).
  template <typename... Args>
  T& emplace(Args&&... args) {
    return value_.emplace(std::forward<Args>(args)...);
  }
  void reset() { value_.reset(); }
  bool has_value() const { return value_.has_value(); }

  /// The value, for `call`; throws std::logic_error when there is none.
  T& in(const char* call) {
    require(call);
    return *value_;
  }
  const T& in(const char* call) const {
    require(call);
    return *value_;
  }

  /// Throws std::logic_error naming `call` when there is no value (for a call that needs the
  /// lifecycle call to have happened, not the value itself).
  void require(const char* call) const {
    if (!value_)
      throw std::logic_error(std::string(plugin_) + ": " + call +
                             (window_ == LifecycleWindow::configured
                                  ? " called before configure() or after cleanup()"
                                  : " called before activate() or after deactivate()"));
  }

 private:
  const char* plugin_;
  LifecycleWindow window_;
  std::optional<T> value_;
};

}  // namespace foresight
