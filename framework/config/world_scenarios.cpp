#include "config/world_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "config/instance_section.hpp"
#include "config/raw_param.hpp"
#include "config/value_ranges.hpp"

namespace foresight::detail {
namespace {

constexpr std::int64_t kMaxForestCount = 10000;
constexpr std::size_t kMaxObstacleGroups = 1000;

const std::vector<std::string> kPaperMotionNames = {"straight", "sinusoid", "vertical_wave",
                                                    "trefoil"};
const std::vector<std::string> kDrawKinds = {"uniform", "normal", "choice"};
const std::string kDrawForms =
    "a number or a draw: {uniform: [low, high]}, {normal: [mean, sd]} or {choice: [values]}";

bool is_path(MotionKind kind) {
  return kind == MotionKind::samples || kind == MotionKind::expression;
}

std::vector<std::string> all_motion_kinds() {
  return std::vector<std::string>(std::begin(kMotionKindNames), std::end(kMotionKindNames));
}

ParamSpec coordinate_rule() {
  return vec3_rule().at_least(-kMaxCoordinate).at_most(kMaxCoordinate);
}

std::optional<Draw> parse_draw(Diagnostics& diagnostics, const Field& field, const DrawRule& rule) {
  if (field.node.IsSequence()) {
    diagnostics.add(field.where, "expected " + kDrawForms + ", got a list");
    return std::nullopt;
  }
  if (!field.node.IsMap()) {
    std::string problem;
    std::optional<ParamValue> value;
    if (const auto raw = to_raw_param(field, &problem))
      value = convert_raw_param(*raw, real_rule(rule.unit), &problem);
    if (!value) {
      diagnostics.add(field.where, "expected " + kDrawForms + ", " + problem);
      return std::nullopt;
    }
    return Draw::fixed(std::get<double>(*value));
  }
  MapReader kinds(diagnostics, field, kDrawKinds);
  if (kinds.entries().size() != 1) {
    if (kinds.entries().empty())
      diagnostics.add(field.where, "expected " + kDrawForms + ", got an empty mapping");
    else
      diagnostics.add(field.where, "a draw has one kind, got " +
                                       std::to_string(kinds.entries().size()) + " keys");
    return std::nullopt;
  }
  const std::string& kind = kinds.entries().front().key;
  const auto found = std::find(kDrawKinds.begin(), kDrawKinds.end(), kind);
  if (found == kDrawKinds.end()) return std::nullopt;  // reported as an unknown key
  const auto values = kinds.value(kind, real_list_rule(rule.unit));
  if (!values) return std::nullopt;
  return Draw{static_cast<Draw::Kind>(1 + (found - kDrawKinds.begin())),
              std::get<std::vector<double>>(*values)};
}

/// Why `draw` breaks `rule`, or empty.
std::string rule_problem(const Draw& draw, const DrawRule& rule) {
  if (std::string problem = draw.problem(); !problem.empty()) return problem;
  if (rule.positive && draw.kind == Draw::Kind::normal)
    return "must be > 0, which a normal draw cannot promise; use uniform or choice";
  for (double v : draw.values) {
    if (rule.positive && !(v > 0.0)) return "must be > 0, got " + draw.describe();
    if (std::abs(v) > rule.largest)
      return "each number must be at most " + format_value(rule.largest) + " in magnitude, got " +
             draw.describe();
  }
  return {};
}

void report_keys_not_for_kind(MapReader& mapping, MotionKind kind) {
  const auto report = [&](const std::vector<std::string>& keys, const std::string& for_what) {
    for (const std::string& key : keys)
      if (mapping.has(key))
        mapping.diagnostics().add(mapping.field(key).where,
                                  "'" + key + "' does not apply to motion " +
                                      motion_kind_name(kind) + " (it is for: " + for_what + ")");
  };
  if (kind != MotionKind::expression) report(expression_keys(), "expression");
  if (kind != MotionKind::samples) report(samples_keys(), "samples");
  if (!is_path(kind)) {
    report({"speed_window"}, "expression, samples");
  }
}

void read_parameters(MapReader& mapping, ObstacleSpec& path) {
  MapReader parameters(mapping.diagnostics(), mapping.field("parameters"), MapReader::AnyKeys{},
                       "a mapping of parameter name -> " + kDrawForms);
  for (const MapReader::Entry& entry : parameters.entries()) {
    ExpressionParameter parameter{entry.key, Draw::fixed(0.0)};
    if (!is_identifier(entry.key) || entry.key.find('-') != std::string::npos)
      mapping.diagnostics().add(
          entry.key_where, "a parameter name is [A-Za-z_][A-Za-z0-9_]*, got '" + entry.key + "'");
    read_draw(parameters, entry.key, DrawRule{}, parameter.value);
    path.parameters.push_back(std::move(parameter));
  }
}

void read_definitions(MapReader& mapping, ObstacleSpec& path) {
  MapReader definitions(mapping.diagnostics(), mapping.field("definitions"), MapReader::AnyKeys{},
                        "a mapping of name -> a muparser expression (a sub-expression)");
  for (const MapReader::Entry& entry : definitions.entries()) {
    ExpressionDefinition definition{entry.key, ""};
    if (!is_identifier(entry.key) || entry.key.find('-') != std::string::npos)
      mapping.diagnostics().add(
          entry.key_where, "a definition name is [A-Za-z_][A-Za-z0-9_]*, got '" + entry.key + "'");
    else if (std::any_of(path.parameters.begin(), path.parameters.end(),
                         [&](const ExpressionParameter& p) { return p.name == entry.key; }))
      mapping.diagnostics().add(entry.key_where, "'" + entry.key +
                                                     "' is a parameter already; parameters and "
                                                     "definitions share one set of names");
    definitions.read(entry.key, text_rule(), definition.expression);
    path.definitions.push_back(std::move(definition));
  }
}

void read_speed_window(MapReader& mapping, ObstacleSpec& path) {
  std::vector<double> window;
  mapping.read("speed_window", real_list_rule("s").sizes({2}).at_least(-kMaxTime).at_most(kMaxTime),
               window);
  if (window.size() != 2) return;
  if (!(window[0] < window[1])) {
    mapping.diagnostics().add(
        mapping.field("speed_window").where,
        "expected [u0, u1] with u0 < u1 (s of the path's own clock), got " + format_value(window));
    return;
  }
  path.path.speed_window = std::array<double, 2>{window[0], window[1]};
}

}  // namespace

const std::vector<std::string>& expression_keys() {
  static const std::vector<std::string> keys = {"x", "y", "z", "parameters", "definitions"};
  return keys;
}

const std::vector<std::string>& samples_keys() {
  static const std::vector<std::string> keys = {"file"};
  return keys;
}

const std::vector<std::string>& path_keys() {
  static const std::vector<std::string> keys = {"x",           "y",    "z",           "parameters",
                                                "definitions", "file", "speed_window"};
  return keys;
}

void read_draw(MapReader& mapping, const std::string& key, const DrawRule& rule, Draw& out) {
  const Field field = mapping.field(key);
  if (!field.present) return;
  const std::optional<Draw> draw = parse_draw(mapping.diagnostics(), field, rule);
  if (!draw) return;
  if (const std::string problem = rule_problem(*draw, rule); !problem.empty()) {
    mapping.diagnostics().add(field.where, problem);
    return;
  }
  out = *draw;
}

void read_path_keys(MapReader& mapping, const std::string& directory, ObstacleSpec& path,
                    std::array<SourceLocation, 3>* expressions_at) {
  if (path.kind == MotionKind::expression) {
    const char* const axes[] = {"x", "y", "z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      mapping.required(axes[axis], "a muparser expression of t (s) giving the obstacle's " +
                                       std::string(axes[axis]) + " in m");
      std::string expression;
      mapping.read(axes[axis], text_rule(), expression);
      const SourceLocation where = mapping.field(axes[axis]).where;
      if (expressions_at != nullptr) (*expressions_at)[axis] = where;
      if (expression.size() > kMaxExpressionLength)
        mapping.diagnostics().add(
            where, "an expression of at most " + std::to_string(kMaxExpressionLength) +
                       " characters, got " + std::to_string(expression.size()));
      else
        path.expressions[axis] = expression;
    }
    read_parameters(mapping, path);
    read_definitions(mapping, path);
  } else {
    mapping.required("file", "a CSV file with header t,x,y,z");
    mapping.read_existing_file("file", directory, path.samples_file);
  }
  read_speed_window(mapping, path);
}

std::vector<NamedMotion> read_named_motions(Diagnostics& diagnostics, const Field& field,
                                            const std::string& directory) {
  MapReader mapping(diagnostics, field, MapReader::AnyKeys{},
                    "a mapping of motion name -> {motion: KIND, ...}");
  std::vector<NamedMotion> motions;
  std::vector<std::string> keys = {"motion", "lateral_offset", "encounter_time"};
  keys.insert(keys.end(), path_keys().begin(), path_keys().end());
  for (const MapReader::Entry& entry : mapping.entries()) {
    NamedMotion named;
    named.name = entry.key;
    named.where = entry.key_where;
    const std::vector<std::string> kinds = all_motion_kinds();
    if (!is_identifier(entry.key))
      diagnostics.add(
          entry.key_where,
          "a motion name is an identifier ([A-Za-z_][A-Za-z0-9_-]*), got '" + entry.key + "'");
    else if (std::find(kinds.begin(), kinds.end(), entry.key) != kinds.end())
      diagnostics.add(entry.key_where,
                      "'" + entry.key + "' is a built-in motion's name; give this one another");
    MapReader motion(diagnostics, entry.value, keys);
    if (!motion.is_mapping()) continue;
    motion.required("motion", "one of " + join_names(kinds));
    if (!motion.has("motion") || !motion.read_choice("motion", kinds, named.motion.kind)) continue;
    report_keys_not_for_kind(motion, named.motion.kind);
    if (!is_path(named.motion.kind) && motion.has("encounter_time"))
      diagnostics.add(motion.field("encounter_time").where,
                      "'encounter_time' does not apply to motion " +
                          std::string(motion_kind_name(named.motion.kind)) +
                          " (it is for: expression, samples)");
    if (is_path(named.motion.kind)) {
      read_path_keys(motion, directory, named.motion);
      motion.read("encounter_time", real_rule("s").at_least(-kMaxTime).at_most(kMaxTime),
                  named.motion.path.path_time);
    }
    if (motion.has("lateral_offset")) {
      Draw offset;
      read_draw(motion, "lateral_offset", DrawRule{"m", false, kMaxCoordinate}, offset);
      named.lateral_offset = offset;
    }
    motions.push_back(std::move(named));
  }
  return motions;
}

std::vector<ObstacleSpec> read_groups(Diagnostics& diagnostics, const Field& field,
                                      const std::vector<NamedMotion>& motions,
                                      std::vector<SourceLocation>* at) {
  std::vector<std::string> path_names;
  for (const NamedMotion& named : motions)
    if (is_path(named.motion.kind)) path_names.push_back(named.name);
  std::vector<ObstacleSpec> obstacles;
  for (const Field& item :
       sequence_items(diagnostics, field, "obstacle group mappings", kMaxObstacleGroups)) {
    MapReader group(diagnostics, item, {"motion", "count", "first_id", "size", "speed"});
    if (!group.is_mapping()) continue;
    group.required("motion", "the name of a path (expression or samples) in world.motions");
    group.required("count", "how many obstacles, an integer in [0, 100000]");
    group.required("first_id", "the first obstacle's id; the group's ids follow it");
    std::string name;
    group.read("motion", text_rule(), name);
    std::int64_t count = 0;
    group.read("count", integer_rule().at_least(0).at_most(kMaxLayoutCount), count);
    std::int64_t first_id = 0;
    group.read("first_id", integer_rule().at_least(0).at_most(kMaxFirstId), first_id);
    Vec3 size = Vec3::Constant(0.3);
    group.read("size", vec3_rule().greater_than(0.0).at_most(kMaxLength), size);
    std::optional<double> speed;
    if (const auto value =
            group.value("speed", real_rule("m/s").greater_than(0.0).at_most(kMaxSpeed)))
      speed = std::get<double>(*value);
    const auto named = std::find_if(motions.begin(), motions.end(), [&](const NamedMotion& m) {
      return m.name == name && is_path(m.motion.kind);
    });
    if (name.empty()) continue;
    if (named == motions.end()) {
      diagnostics.add(group.field("motion").where,
                      "'" + name + "' is not a path of world.motions" +
                          did_you_mean(name, path_names) +
                          "; a group flies a named expression or samples motion (the paths "
                          "there: " +
                          join_names(path_names) + ")");
      continue;
    }
    for (std::int64_t k = 0; k < count; ++k) {
      ObstacleSpec obstacle = named->motion;
      obstacle.id = first_id + k;
      obstacle.half_extent = 0.5 * size;
      obstacle.path.speed = speed;
      obstacles.push_back(std::move(obstacle));
      at->push_back(group.field("first_id").where);
    }
  }
  return obstacles;
}

ForestSpec read_forest(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field,
                    {"count", "x", "y", "ground", "width", "height", "keep_clear"});
  ForestSpec forest;
  mapping.required("count", "how many trees, an integer in [0, 10000]");
  mapping.required("x", "[low, high] in m: where the trunks stand along x");
  mapping.required("y", "[low, high] in m: where the trunks stand along y");
  std::int64_t count = 0;
  mapping.read("count", integer_rule().at_least(0).at_most(kMaxForestCount), count);
  forest.count = static_cast<int>(count);
  for (const auto& [key, range] :
       {std::pair<const char*, std::array<double, 2>*>{"x", &forest.x}, {"y", &forest.y}}) {
    std::vector<double> values;
    mapping.read(key,
                 real_list_rule("m").sizes({2}).at_least(-kMaxCoordinate).at_most(kMaxCoordinate),
                 values);
    if (values.size() != 2) continue;
    if (values[0] > values[1])
      diagnostics.add(mapping.field(key).where,
                      "expected [low, high] with low <= high, got " + format_value(values));
    *range = {values[0], values[1]};
  }
  mapping.read("ground", real_rule("m").at_least(-kMaxCoordinate).at_most(kMaxCoordinate),
               forest.ground);
  read_draw(mapping, "width", DrawRule{"m", true, 100.0}, forest.width);
  read_draw(mapping, "height", DrawRule{"m", true, 1000.0}, forest.height);
  mapping.read("keep_clear", real_rule("m").at_least(0.0).at_most(1000.0), forest.keep_clear);
  return forest;
}

BoundsSpec read_bounds(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field, {"floor", "min", "max"});
  BoundsSpec bounds;
  bounds.where = field.where;
  // floor: a height, or none for open space (the paper's simulation: Tables 1 and 2).
  const Field floor = mapping.field("floor");
  double height = 0.0;
  if (floor.present && floor.node.IsScalar() && floor.node.Scalar() == "none") {
    bounds.floor.reset();
  } else if (floor.present && !YAML::convert<double>::decode(floor.node, height)) {
    diagnostics.add(floor.where,
                    "expected a real (m) or none (no floor), got " + describe(floor.node));
  } else {
    mapping.read("floor", real_rule("m").at_least(-kMaxCoordinate).at_most(kMaxCoordinate),
                 *bounds.floor);
  }
  if (mapping.has("min") != mapping.has("max")) {
    diagnostics.add(mapping.field(mapping.has("min") ? "min" : "max").where,
                    "the bounds' box needs both min and max (or neither)");
    return bounds;
  }
  if (!mapping.has("min")) return bounds;
  const auto min_value = mapping.value("min", coordinate_rule());
  const auto max_value = mapping.value("max", coordinate_rule());
  if (!min_value || !max_value) return bounds;
  const auto& min_list = std::get<std::vector<double>>(*min_value);
  const auto& max_list = std::get<std::vector<double>>(*max_value);
  const Vec3 min(min_list[0], min_list[1], min_list[2]);
  const Vec3 max(max_list[0], max_list[1], max_list[2]);
  if (!(min.array() < max.array()).all()) {
    diagnostics.add(mapping.field("max").where,
                    "the bounds' box needs min < max on every axis, got min " +
                        format_value(std::vector<double>(min.data(), min.data() + 3)) + ", max " +
                        format_value(std::vector<double>(max.data(), max.data() + 3)));
    return bounds;
  }
  bounds.min = min;
  bounds.max = max;
  return bounds;
}

void check_agent_in_bounds(Diagnostics& diagnostics, const PipelineSpec& spec,
                           const AgentSpec& agent) {
  if (!spec.world) return;
  const BoundsSpec& bounds = spec.world->bounds;
  const double r = agent.radius;
  for (const auto& [what, point] :
       {std::pair<const char*, Vec3>{"start", agent.start}, {"goal", agent.goal}}) {
    std::string problem;
    if (bounds.floor && !(point.z() - r > *bounds.floor))
      problem = "is not above world.bounds.floor (z = " + format_value(*bounds.floor) + ")";
    else if (bounds.min && bounds.max &&
             !((point.array() - r > bounds.min->array()).all() &&
               (point.array() + r < bounds.max->array()).all()))
      problem = "is not inside the box of world.bounds";
    if (problem.empty()) continue;
    diagnostics.add(agent.where,
                    "agent '" + agent.name + "': its sphere (radius " + format_value(r) +
                        " m) at its " + what + " " +
                        format_value(std::vector<double>(point.data(), point.data() + 3)) + " " +
                        problem + "; touching a bound is leaving it, so every run would fail");
  }
}

}  // namespace foresight::detail

namespace foresight {

void set_layout_motion(WorldSpec& world, const std::string& name) {
  LayoutPlacement& placement = world.layout.value();
  CrossingLayoutSpec& layout = placement.layout;
  const auto paper =
      std::find(detail::kPaperMotionNames.begin(), detail::kPaperMotionNames.end(), name);
  if (paper != detail::kPaperMotionNames.end()) {
    layout.motion = static_cast<MotionKind>(paper - detail::kPaperMotionNames.begin());
    layout.path = ObstacleSpec();
    layout.lateral_offset = placement.own_lateral_offset;
    placement.motion = name;
    return;
  }
  const auto named = std::find_if(world.motions.begin(), world.motions.end(),
                                  [&name](const NamedMotion& m) { return m.name == name; });
  if (named == world.motions.end()) {
    std::vector<std::string> names = detail::kPaperMotionNames;
    for (const NamedMotion& motion : world.motions) names.push_back(motion.name);
    throw std::invalid_argument("no motion named '" + name + "'" + did_you_mean(name, names) +
                                "; the motions are " + detail::join_names(names) +
                                " (world.motions names the others)");
  }
  layout.motion = named->motion.kind;
  layout.path = detail::is_path(named->motion.kind) ? named->motion : ObstacleSpec();
  layout.lateral_offset = named->lateral_offset.value_or(placement.own_lateral_offset);
  placement.motion = name;
}

}  // namespace foresight
