// Manifest: how a plugin library tells the loader what it is and what it was built with.
//
// Each plugin library exports exactly one symbol, `foresight_plugin_manifest`, a function returning
// a Manifest. The loader reads it before calling any factory and refuses the library, with a
// message that says what differs, when the ABI version, the size of any SDK type, the compiler,
// the C++ standard, the Eigen version or an ABI-changing library setting differs from its own.
// abi_version and manifest_size come first so that they can be read whatever the rest of a future
// layout looks like.
//
// A plugin library declares its plugins once, in one source file:
//
//   FORESIGHT_PLUGIN_LIBRARY(
//       FORESIGHT_PLUGIN(my::KalmanPredictor, "my_kf", "1.2.0", "Constant-velocity Kalman filter"),
//       FORESIGHT_PLUGIN(my::SmoothedPredictor, "my_smooth", "1.2.0", "..."))
//
// The plugin kind follows from the class's base (Predictor, Planner, Sensing or Output).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <type_traits>

#include "foresight/agent_state.hpp"
#include "foresight/errors.hpp"
#include "foresight/forecast.hpp"
#include "foresight/measurement.hpp"
#include "foresight/output.hpp"
#include "foresight/params.hpp"
#include "foresight/planner.hpp"
#include "foresight/plugin.hpp"
#include "foresight/predictor.hpp"
#include "foresight/run_metrics.hpp"
#include "foresight/sensing.hpp"
#include "foresight/trajectory.hpp"
#include "foresight/version.hpp"

namespace foresight {

/// sizeof() of every type that crosses the plugin boundary, as the plugin was compiled.
struct SdkTypeSizes {
  std::uint32_t measurement;
  std::uint32_t agent_state;
  std::uint32_t trajectory_piece;
  std::uint32_t trajectory;
  std::uint32_t forecast;
  std::uint32_t param_spec;
  std::uint32_t params;
  std::uint32_t plugin_context;
  std::uint32_t update_outcome;
  std::uint32_t track_estimate;
  std::uint32_t shared_trajectory;
  std::uint32_t planning_problem;
  std::uint32_t plan_result;
  std::uint32_t validation;
  std::uint32_t run_info;
  std::uint32_t step_record;
  std::uint32_t plan_record;
  std::uint32_t run_metrics;
};

/// The names of SdkTypeSizes' fields, in order, for the loader's messages.
inline constexpr const char* kSdkTypeNames[] = {
    "Measurement",      "AgentState",      "TrajectoryPiece", "Trajectory",    "Forecast",
    "ParamSpec",        "Params",          "PluginContext",   "UpdateOutcome", "TrackEstimate",
    "SharedTrajectory", "PlanningProblem", "PlanResult",      "Validation",    "RunInfo",
    "StepRecord",       "PlanRecord",      "RunMetrics"};

inline constexpr SdkTypeSizes sdk_type_sizes() {
  return {sizeof(Measurement),   sizeof(AgentState),       sizeof(TrajectoryPiece),
          sizeof(Trajectory),    sizeof(Forecast),         sizeof(ParamSpec),
          sizeof(Params),        sizeof(PluginContext),    sizeof(UpdateOutcome),
          sizeof(TrackEstimate), sizeof(SharedTrajectory), sizeof(PlanningProblem),
          sizeof(PlanResult),    sizeof(Validation),       sizeof(RunInfo),
          sizeof(StepRecord),    sizeof(PlanRecord),       sizeof(RunMetrics)};
}

#define FORESIGHT_DETAIL_STRINGIZE2(x) #x
#define FORESIGHT_DETAIL_STRINGIZE(x) FORESIGHT_DETAIL_STRINGIZE2(x)
#if defined(__clang__)
#define FORESIGHT_COMPILER_ID "Clang " FORESIGHT_DETAIL_STRINGIZE(__clang_major__)
#elif defined(__GNUC__)
#define FORESIGHT_COMPILER_ID "GCC " FORESIGHT_DETAIL_STRINGIZE(__GNUC__)
#else
#define FORESIGHT_COMPILER_ID "unknown"
#endif
#if defined(_GLIBCXX_DEBUG)
#define FORESIGHT_DETAIL_GLIBCXX_DEBUG 1
#else
#define FORESIGHT_DETAIL_GLIBCXX_DEBUG 0
#endif
#if defined(NDEBUG)
#define FORESIGHT_DETAIL_BUILD_TYPE "optimised (NDEBUG)"
#else
#define FORESIGHT_DETAIL_BUILD_TYPE "debug (assertions on)"
#endif

/// What the library was built with. Everything but build_type changes the ABI; build_type
/// (NDEBUG) changes no SDK layout and is reported, not refused.
struct BuildSignature {
  const char* framework_version;
  const char* compiler;  ///< compiler family and major version
  long cplusplus;        ///< __cplusplus
  int eigen_world;
  int eigen_major;
  int eigen_minor;
  int eigen_max_static_align_bytes;
  int glibcxx_debug;  ///< _GLIBCXX_DEBUG changes the layout of every standard container
  const char* build_type;
};

inline constexpr BuildSignature build_signature() {
  return {FORESIGHT_VERSION,
          FORESIGHT_COMPILER_ID,
          __cplusplus,
          EIGEN_WORLD_VERSION,
          EIGEN_MAJOR_VERSION,
          EIGEN_MINOR_VERSION,
          EIGEN_MAX_STATIC_ALIGN_BYTES,
          FORESIGHT_DETAIL_GLIBCXX_DEBUG,
          FORESIGHT_DETAIL_BUILD_TYPE};
}

/// One plugin in a library. `create` makes a new instance owned by the caller (the host wraps it
/// so that the library stays loaded while the instance lives).
struct PluginEntry {
  PluginKind kind;
  const char* name;
  const char* version;
  const char* description;
  Plugin* (*create)();
};

struct Manifest {
  std::uint32_t abi_version;
  std::uint32_t manifest_size;
  SdkTypeSizes sizes;
  BuildSignature build;
  const PluginEntry* entries;
  std::uint32_t entry_count;
};

using ManifestFunction = const Manifest*();
inline constexpr const char* kManifestSymbol = "foresight_plugin_manifest";

namespace detail {

template <typename T>
constexpr PluginKind kind_of() {
  static_assert(std::is_base_of_v<Predictor, T> || std::is_base_of_v<Planner, T> ||
                    std::is_base_of_v<Sensing, T> || std::is_base_of_v<Output, T>,
                "a plugin class derives from foresight::Predictor, Planner, Sensing or Output");
  if constexpr (std::is_base_of_v<Predictor, T>)
    return PluginKind::predictor;
  else if constexpr (std::is_base_of_v<Planner, T>)
    return PluginKind::planner;
  else if constexpr (std::is_base_of_v<Sensing, T>)
    return PluginKind::sensing;
  else
    return PluginKind::output;
}

template <typename T>
Plugin* create_plugin() {
  static_assert(std::is_default_constructible_v<T>, "a plugin class is default-constructible");
  return new T();
}

template <typename T>
constexpr PluginEntry make_entry(const char* name, const char* version, const char* description) {
  return {kind_of<T>(), name, version, description, &create_plugin<T>};
}

inline Manifest make_manifest(const PluginEntry* entries, std::uint32_t count) {
  return {FORESIGHT_ABI_VERSION, sizeof(Manifest), sdk_type_sizes(),
          build_signature(),     entries,          count};
}

}  // namespace detail
}  // namespace foresight

#define FORESIGHT_PLUGIN(Class, name, version, description) \
  ::foresight::detail::make_entry<Class>(name, version, description)

#define FORESIGHT_PLUGIN_LIBRARY(...)                                                 \
  extern "C" __attribute__((visibility("default"))) const ::foresight::Manifest*      \
  foresight_plugin_manifest() {                                                       \
    static const ::foresight::PluginEntry entries[] = {__VA_ARGS__};                  \
    static const ::foresight::Manifest manifest = ::foresight::detail::make_manifest( \
        entries, static_cast<std::uint32_t>(sizeof(entries) / sizeof(entries[0])));   \
    return &manifest;                                                                 \
  }
