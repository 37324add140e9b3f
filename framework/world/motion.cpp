#include "world/motion.hpp"

#include "world/analytic_motions.hpp"
#include "world/expression_motion.hpp"
#include "world/path_motion.hpp"
#include "world/samples_motion.hpp"

namespace foresight {

std::unique_ptr<Motion> make_motion(const ObstacleSpec& spec, const std::string& base_directory) {
  switch (spec.kind) {
    case MotionKind::samples:
      return detail::timed_path(detail::make_samples_motion(spec.samples_file, base_directory),
                                spec.path, spec.anchor, spec.anchor_time);
    case MotionKind::expression:
      return detail::timed_path(
          detail::make_expression_motion(spec.expressions, spec.parameters, spec.definitions),
          spec.path, spec.anchor, spec.anchor_time);
    default:
      return detail::make_analytic_motion(spec);
  }
}

}  // namespace foresight
