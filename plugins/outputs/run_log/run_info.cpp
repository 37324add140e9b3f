#include "run_info.hpp"

namespace foresight::detail {
namespace {

using Json = nlohmann::ordered_json;

Json vector(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace

Json run_info_json(const RunInfo& info, const std::vector<ObstacleSize>& obstacles) {
  Json j;
  j["seed"] = info.seed;
  j["config"] = info.config_path;
  j["step"] = info.step;
  j["agents"] = Json::array();
  for (const AgentDescription& agent : info.agents) {
    Json a;
    a["name"] = agent.name;
    a["radius"] = agent.radius;
    a["start"] = vector(agent.start);
    a["goal"] = vector(agent.goal);
    a["predictor"] = agent.predictor;
    a["planner"] = agent.planner;
    j["agents"].push_back(a);
  }
  j["obstacles"] = Json::array();
  for (const auto& [id, half_extent] : obstacles) {
    Json o;
    o["id"] = id;
    o["half_extent"] = vector(half_extent);
    j["obstacles"].push_back(o);
  }
  return j;
}

}  // namespace foresight::detail
