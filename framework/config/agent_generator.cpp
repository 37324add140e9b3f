#include "config/agent_generator.hpp"

#include "config/instance_section.hpp"
#include "world/formation.hpp"

namespace foresight::detail {

std::vector<AgentSpec> read_agent_generator(Diagnostics& diagnostics, const Field& field,
                                            SourceLocation* predictor_at,
                                            SourceLocation* planner_at) {
  MapReader mapping(
      diagnostics, field,
      {"swap", "count", "formation_radius", "center", "name", "radius", "perception_range",
       "grace_period", "goal_tolerance", "replan_period", "predictor", "planner"});
  mapping.required("swap",
                   "circle or sphere: where the agents start, each flying to the antipodal "
                   "point");
  mapping.required("count", "the number of agents, an integer in [1, 1000]");
  mapping.required("formation_radius", "the circle's or sphere's radius in m");
  mapping.required("predictor", "the name of an instance in `predictors`");
  mapping.required("planner", "the name of an instance in `planners`");
  FormationKind kind = FormationKind::circle;
  const bool kind_read = mapping.read_choice("swap", {"circle", "sphere"}, kind);
  std::int64_t count = 0;
  mapping.read("count", integer_rule().at_least(1).at_most(kMaxGeneratedAgents), count);
  double formation_radius = 0.0;
  mapping.read("formation_radius", real_rule("m").greater_than(0.0).at_most(1e4), formation_radius);
  Vec3 centre = Vec3::Zero();
  mapping.read("center", vec3_rule().at_least(-1e6).at_most(1e6), centre);
  std::string prefix = "uav";
  mapping.read("name", text_rule(), prefix);
  if (!is_identifier(prefix))
    diagnostics.add(mapping.field("name").where,
                    "the agents' name prefix is an identifier ([A-Za-z_][A-Za-z0-9_-]*), got \"" +
                        prefix + "\"");
  AgentSpec agent;
  agent.where = field.where;
  mapping.read("radius", real_rule("m").greater_than(0.0), agent.radius);
  mapping.read("perception_range", real_rule("m").greater_than(0.0), agent.perception_range);
  mapping.read("grace_period", real_rule("s").at_least(0.0), agent.grace_period);
  mapping.read("goal_tolerance", real_rule("m").greater_than(0.0), agent.goal_tolerance);
  mapping.read("replan_period", real_rule("s").greater_than(0.0), agent.replan_period);
  mapping.read("predictor", text_rule(), agent.predictor);
  mapping.read("planner", text_rule(), agent.planner);
  *predictor_at = mapping.field("predictor").where;
  *planner_at = mapping.field("planner").where;
  std::vector<AgentSpec> agents;
  if (!kind_read || count < 1 || !(formation_radius > 0.0)) return agents;
  const std::vector<SwapRoute> routes =
      swap_formation(kind, static_cast<int>(count), formation_radius, centre);
  for (std::size_t i = 0; i < routes.size(); ++i) {
    AgentSpec each = agent;
    each.name = prefix + std::to_string(i);
    each.start = routes[i].start;
    each.goal = routes[i].goal;
    agents.push_back(std::move(each));
  }
  return agents;
}

}  // namespace foresight::detail
