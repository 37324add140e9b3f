// Converting a value as written in the YAML (a RawParam: scalar text or a list of it) to the type a
// schema declares. Plugin parameters (params_for) and the pipeline's own keys share these rules:
//   bool     true or false (also True/TRUE, False/FALSE)
//   integer  a whole number written without a decimal point or exponent, e.g. 3, -2, +7
//   real     any finite number, integers included, e.g. 1, 0.5, 2e-3 (inf and nan are rejected)
//   text     any scalar
//   list     a YAML sequence of reals; a scalar where a list belongs, or a list where a scalar
//            belongs, is a type error (the message shows the scalar as a list of a length the
//            spec allows: [3] for a list of one, [3, 3, 3] where only 3 elements are allowed)
// Quoting does not change how a scalar is read: "0.5" is the real 0.5 where a real is expected.
#pragma once

#include <optional>
#include <string>

#include "config/pipeline_spec.hpp"
#include "foresight/params.hpp"

namespace foresight::detail {

/// `raw` as a value of `spec`'s type; when it is not one, nullopt and *problem says what was
/// given instead (e.g. `got "fast"`), for the caller to put after "expected <what is allowed>, ".
/// Only the type is checked here (and the list lengths, for the hint); ranges are the caller's.
std::optional<ParamValue> convert_raw_param(const RawParam& raw, const ParamSpec& spec,
                                            std::string* problem);

/// The value as written, for messages: 3, "fast", [1, 2].
std::string format_raw(const RawParam& raw);

}  // namespace foresight::detail
