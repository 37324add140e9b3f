#include "config/world_section.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include "config/value_ranges.hpp"
#include "config/world_scenarios.hpp"

namespace foresight::detail {
namespace {

using Kinds = std::vector<MotionKind>;

const Kinds kPaperMotions = {MotionKind::straight, MotionKind::sinusoid, MotionKind::vertical_wave,
                             MotionKind::trefoil};
const Kinds kPeriodicMotions = {MotionKind::sinusoid, MotionKind::vertical_wave,
                                MotionKind::trefoil};

constexpr double kMinWavelength = 1e-3;        // m: the sinusoid's omega is 2 pi B / wavelength
constexpr double kHorizontalTolerance = 1e-9;  // the world module's test for a horizontal heading

std::string motion_name(MotionKind kind) { return kMotionKindNames[static_cast<int>(kind)]; }

std::vector<std::string> motion_names(const Kinds& kinds) {
  std::vector<std::string> names;
  std::transform(kinds.begin(), kinds.end(), std::back_inserter(names), motion_name);
  return names;
}

/// A key that only some motions use.
struct KeyUse {
  std::string key;
  Kinds kinds;
};

const Kinds kPaths = {MotionKind::samples, MotionKind::expression};
const Kinds kAllMotions = {MotionKind::straight, MotionKind::sinusoid, MotionKind::vertical_wave,
                           MotionKind::trefoil,  MotionKind::samples,  MotionKind::expression};

const std::vector<KeyUse> kObstacleKeyUses = {
    {"speed", kAllMotions},
    {"anchor", kPaperMotions},
    {"anchor_time", kPaperMotions},
    {"heading", {MotionKind::straight, MotionKind::sinusoid}},
    {"phase", kPeriodicMotions},
    {"shape", kPeriodicMotions},
    {"file", {MotionKind::samples}},
    {"x", {MotionKind::expression}},
    {"y", {MotionKind::expression}},
    {"z", {MotionKind::expression}},
    {"parameters", {MotionKind::expression}},
    {"definitions", {MotionKind::expression}},
    {"speed_window", kPaths},
};

const std::vector<KeyUse> kShapeKeyUses = {
    {"sinusoid_amplitude", {MotionKind::sinusoid}},
    {"sinusoid_wavelength", {MotionKind::sinusoid}},
    {"vertical_amplitude", {MotionKind::vertical_wave}},
    {"trefoil_scale", {MotionKind::trefoil}},
};

std::vector<std::string> keys_of(const std::vector<KeyUse>& uses) {
  std::vector<std::string> keys;
  for (const KeyUse& use : uses) keys.push_back(use.key);
  return keys;
}

/// Reports each key of `mapping` that motion `kind` does not use.
void report_keys_not_for(MapReader& mapping, const std::vector<KeyUse>& uses, MotionKind kind) {
  for (const KeyUse& use : uses) {
    if (!mapping.has(use.key)) continue;
    if (std::find(use.kinds.begin(), use.kinds.end(), kind) != use.kinds.end()) continue;
    mapping.diagnostics().add(mapping.field(use.key).where,
                              "'" + use.key + "' does not apply to motion " + motion_name(kind) +
                                  " (it is for: " + join_names(motion_names(use.kinds)) + ")");
  }
}

ParamSpec length_rule() { return real_rule("m").greater_than(0.0).at_most(kMaxLength); }
ParamSpec speed_rule() { return real_rule("m/s").greater_than(0.0).at_most(kMaxSpeed); }
ParamSpec size_rule() { return vec3_rule().greater_than(0.0).at_most(kMaxLength); }

void read_shape_keys(MapReader& mapping, MotionShape& shape) {
  mapping.read("sinusoid_amplitude", length_rule(), shape.sinusoid_amplitude);
  mapping.read("sinusoid_wavelength", real_rule("m").at_least(kMinWavelength).at_most(kMaxLength),
               shape.sinusoid_wavelength);
  mapping.read("vertical_amplitude", length_rule(), shape.vertical_amplitude);
  mapping.read("trefoil_scale", real_rule().greater_than(0.0).at_most(kMaxLength),
               shape.trefoil_scale);
}

/// An obstacle's shape: a key for another motion would be silently ignored, so it is an error.
void read_obstacle_shape(Diagnostics& diagnostics, const Field& field, MotionKind kind,
                         MotionShape& shape) {
  MapReader mapping(diagnostics, field, keys_of(kShapeKeyUses));
  read_shape_keys(mapping, shape);
  report_keys_not_for(mapping, kShapeKeyUses, kind);
}

/// A layout's shape may set every motion's keys: a bench's motion sweep (bench.motions) flies the
/// same layout under each motion, and each takes its own keys from here.
void read_layout_shape(Diagnostics& diagnostics, const Field& field, MotionShape& shape) {
  MapReader mapping(diagnostics, field, keys_of(kShapeKeyUses));
  read_shape_keys(mapping, shape);
}

/// `size` (full edge lengths) as a half extent.
void read_size(MapReader& mapping, Vec3& half_extent) {
  Vec3 size = 2.0 * half_extent;
  mapping.read("size", size_rule(), size);
  half_extent = 0.5 * size;
}

LayoutPlacement read_layout(Diagnostics& diagnostics, const Field& field,
                            const std::vector<NamedMotion>& motions, SourceLocation* agent_at) {
  MapReader mapping(diagnostics, field,
                    {"count", "motion", "speed", "size", "shape", "first_fraction", "last_fraction",
                     "jitter", "nominal_speed", "nominal_acceleration", "max_heading_deviation",
                     "first_id", "agent", "lateral_offset"});
  LayoutPlacement placement;
  CrossingLayoutSpec& layout = placement.layout;
  std::int64_t count = layout.count;
  mapping.read("count", integer_rule().at_least(0).at_most(kMaxLayoutCount), count);
  layout.count = static_cast<int>(count);
  mapping.read("motion", text_rule(), placement.motion);
  read_draw(mapping, "lateral_offset", DrawRule{"m", false, kMaxCoordinate},
            placement.own_lateral_offset);
  mapping.read("speed", speed_rule(), layout.speed);
  read_size(mapping, layout.half_extent);
  read_layout_shape(diagnostics, mapping.field("shape"), layout.shape);
  mapping.read("first_fraction", real_rule().at_least(0.0).at_most(1.0), layout.first_fraction);
  mapping.read("last_fraction", real_rule().at_least(0.0).at_most(1.0), layout.last_fraction);
  if (layout.last_fraction < layout.first_fraction)
    diagnostics.add(mapping.field("last_fraction").where,
                    "last_fraction must be at least first_fraction (" +
                        format_value(layout.first_fraction) + "), got " +
                        format_value(layout.last_fraction));
  mapping.read("jitter", real_rule("m").at_least(0.0).at_most(kMaxLength), layout.jitter);
  mapping.read("nominal_speed", speed_rule(), layout.nominal_speed);
  mapping.read("nominal_acceleration",
               real_rule("m/s^2").greater_than(0.0).at_most(kMaxAcceleration),
               layout.nominal_acceleration);
  mapping.read("max_heading_deviation", real_rule("rad").at_least(0.0).at_most(kPi),
               layout.max_heading_deviation);
  mapping.read("first_id", integer_rule().at_least(0).at_most(kMaxFirstId), layout.first_id);
  mapping.read("agent", text_rule(), placement.agent);
  *agent_at = mapping.field("agent").where;
  WorldSpec world;
  world.motions = motions;
  world.layout = placement;
  try {
    set_layout_motion(world, placement.motion);
  } catch (const std::invalid_argument& error) {
    diagnostics.add(mapping.field("motion").where, error.what());
  }
  return *world.layout;
}

void read_paper_motion(MapReader& mapping, ObstacleSpec& obstacle) {
  mapping.required("anchor", "[x, y, z] in m: where a " + motion_name(obstacle.kind) +
                                 " obstacle is at anchor_time");
  mapping.read("speed", speed_rule(), obstacle.speed);
  mapping.read("anchor", point_rule(), obstacle.anchor);
  mapping.read("anchor_time", real_rule("s").at_least(-kMaxTime).at_most(kMaxTime),
               obstacle.anchor_time);
  mapping.read("heading", vec3_rule().at_least(-kMaxCoordinate).at_most(kMaxCoordinate),
               obstacle.heading);
  if (!(obstacle.heading.norm() > 0.0)) {
    mapping.diagnostics().add(mapping.field("heading").where,
                              "heading is a direction and must not be [0, 0, 0]");
  } else if (obstacle.kind == MotionKind::sinusoid &&
             std::abs(obstacle.heading.z()) > kHorizontalTolerance * obstacle.heading.norm()) {
    mapping.diagnostics().add(mapping.field("heading").where,
                              "a sinusoid travels horizontally (it oscillates along z): heading "
                              "must have z = 0, got " +
                                  format_value(std::vector<double>(obstacle.heading.data(),
                                                                   obstacle.heading.data() + 3)));
  }
  mapping.read("phase", real_rule("rad").at_least(-kMaxAngle).at_most(kMaxAngle), obstacle.phase);
  read_obstacle_shape(mapping.diagnostics(), mapping.field("shape"), obstacle.kind, obstacle.shape);
}

/// A path obstacle: its formulas or file, where its expressions are, and an optional speed that
/// retimes it.
void read_path_obstacle(MapReader& mapping, const std::string& directory, ObstacleSpec& obstacle,
                        std::array<SourceLocation, 3>& expressions_at) {
  read_path_keys(mapping, directory, obstacle, &expressions_at);
  if (const auto speed = mapping.value("speed", speed_rule()))
    obstacle.path.speed = std::get<double>(*speed);
}

/// An obstacle as read, with the place of its id when the id is valid, and of its expressions.
struct ReadObstacle {
  ObstacleSpec spec;
  std::optional<SourceLocation> id_at;
  std::array<SourceLocation, 3> expressions_at;
};

ReadObstacle read_obstacle(Diagnostics& diagnostics, const Field& field,
                           const std::string& directory) {
  std::vector<std::string> keys = {"id", "size", "motion"};
  for (const std::string& key : keys_of(kObstacleKeyUses)) keys.push_back(key);
  MapReader mapping(diagnostics, field, keys);
  ReadObstacle read;
  read.expressions_at.fill(field.where);
  ObstacleSpec& obstacle = read.spec;
  if (!mapping.is_mapping()) return read;
  mapping.required("id", "a unique integer >= 0");
  if (const auto id = mapping.value("id", integer_rule().at_least(0))) {
    obstacle.id = std::get<std::int64_t>(*id);
    read.id_at = mapping.field("id").where;
  }
  read_size(mapping, obstacle.half_extent);
  const std::vector<std::string> all_motions(std::begin(kMotionKindNames),
                                             std::end(kMotionKindNames));
  // Which keys a motion needs depends on the motion: with an unknown one, say only that.
  if (!mapping.read_choice("motion", all_motions, obstacle.kind)) return read;
  report_keys_not_for(mapping, kObstacleKeyUses, obstacle.kind);
  switch (obstacle.kind) {
    case MotionKind::straight:
    case MotionKind::sinusoid:
    case MotionKind::vertical_wave:
    case MotionKind::trefoil:
      read_paper_motion(mapping, obstacle);
      break;
    case MotionKind::samples:
    case MotionKind::expression:
      read_path_obstacle(mapping, directory, obstacle, read.expressions_at);
      break;
  }
  return read;
}

AxisAlignedBox read_static_box(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field, {"center", "size"});
  AxisAlignedBox box;
  mapping.required("center", "[x, y, z] in m");
  mapping.required("size", "full edge lengths [x, y, z] in m, each > 0");
  mapping.read("center", point_rule(), box.center);
  read_size(mapping, box.half_extent);
  return box;
}

/// Reports each obstacle id given twice, or also made by the layout.
void report_repeated_ids(Diagnostics& diagnostics, const std::optional<LayoutPlacement>& layout,
                         const std::vector<ReadObstacle>& obstacles) {
  const auto made_by_layout = [&layout](ObstacleId id) {
    return layout && id >= layout->layout.first_id &&
           id - layout->layout.first_id < layout->layout.count;
  };
  std::map<ObstacleId, int> first_line;
  std::set<std::pair<int, int>> reported;  // a group's obstacles share one place: report it once
  for (const ReadObstacle& obstacle : obstacles) {
    if (!obstacle.id_at) continue;
    const ObstacleId id = obstacle.spec.id;
    std::string conflict;
    if (made_by_layout(id)) {
      conflict = "world.layout makes ids " + std::to_string(layout->layout.first_id) + " to " +
                 std::to_string(layout->layout.first_id + layout->layout.count - 1);
    } else if (const auto earlier = first_line.find(id); earlier != first_line.end()) {
      conflict = "first given at line " + std::to_string(earlier->second);
    } else {
      first_line.emplace(id, obstacle.id_at->line);
      continue;
    }
    if (!reported.emplace(obstacle.id_at->line, obstacle.id_at->column).second) continue;
    diagnostics.add(*obstacle.id_at,
                    "duplicate obstacle id " + std::to_string(id) + " (" + conflict + ")");
  }
}

}  // namespace

WorldSection read_world(Diagnostics& diagnostics, const Field& field,
                        const std::string& directory) {
  WorldSection section;
  WorldSpec& world = section.spec;
  world.where = field.where;
  MapReader mapping(
      diagnostics, field,
      {"layout", "obstacles", "static_boxes", "motions", "groups", "forest", "bounds"});
  world.layout_where = mapping.field("layout").where;
  world.motions = read_named_motions(diagnostics, mapping.field("motions"), directory);
  if (mapping.has("layout"))
    world.layout =
        read_layout(diagnostics, mapping.field("layout"), world.motions, &section.layout_agent_at);
  std::vector<ReadObstacle> obstacles;
  for (const Field& obstacle : sequence_items(diagnostics, mapping.field("obstacles"),
                                              "obstacle mappings", kMaxListedObstacles)) {
    obstacles.push_back(read_obstacle(diagnostics, obstacle, directory));
    world.obstacles_where.push_back(obstacle.where);
  }
  std::vector<SourceLocation> group_places;
  std::vector<ObstacleSpec> grouped =
      read_groups(diagnostics, mapping.field("groups"), world.motions, &group_places);
  for (std::size_t k = 0; k < grouped.size(); ++k) {
    ReadObstacle read{std::move(grouped[k]), group_places[k], {}};
    read.expressions_at.fill(group_places[k]);
    obstacles.push_back(std::move(read));
    world.obstacles_where.push_back(group_places[k]);
  }
  report_repeated_ids(diagnostics, world.layout, obstacles);
  for (ReadObstacle& obstacle : obstacles) {
    world.obstacles.push_back(std::move(obstacle.spec));
    world.expressions_where.push_back(obstacle.expressions_at);
  }
  for (const Field& box :
       sequence_items(diagnostics, mapping.field("static_boxes"),
                      "box mappings {center: [x, y, z], size: [x, y, z]}", kMaxStaticBoxes))
    world.static_boxes.push_back(read_static_box(diagnostics, box));
  if (mapping.has("forest")) world.forest = read_forest(diagnostics, mapping.field("forest"));
  world.bounds = read_bounds(diagnostics, mapping.field("bounds"));
  if (!mapping.has("bounds")) world.bounds.where = field.where;
  return section;
}

}  // namespace foresight::detail
