#include "comm/comm_bus.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foresight {

namespace {

/// Sebastiano Vigna's splitmix64 finaliser: a bijective mix with good avalanche, so nearby
/// (seed, sender, receiver) triples give unrelated generator seeds.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Output `index` of the SplitMix64 stream seeded with `seed`, as uniform in [0, 1) from its top
/// 53 bits: identical on every standard library.
double uniform01(std::uint64_t seed, std::uint64_t index) {
  constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;  // the stream's increment
  return static_cast<double>(splitmix64(seed + index * kGamma) >> 11) * 0x1.0p-53;
}

void check_non_negative(double value, const char* field) {
  if (!(std::isfinite(value) && value >= 0.0))
    throw std::invalid_argument(std::string("CommBus: ") + field +
                                " must be a finite value >= 0 s, got " + std::to_string(value));
}

/// The grid's cells are this much (relative) wider than the range.
constexpr double kCellSlack = 1e-9;
/// Coordinates beyond this many cells from the origin make the receivers a scan of every pair:
/// there the rounding of position / side nears kCellSlack.
constexpr double kMaxCells = 1e6;

/// Heap order for std::push_heap/pop_heap: the earliest arrival (then the earliest send) on top.
struct ArrivesLater {
  template <typename InFlight>
  bool operator()(const InFlight& a, const InFlight& b) const {
    if (a.arrival != b.arrival) return a.arrival > b.arrival;
    return a.sequence > b.sequence;
  }
};

}  // namespace

CommBus::CommBus(std::size_t agent_count, CommOptions options, std::uint64_t seed)
    : agent_count_(agent_count),
      options_(options),
      seed_(seed),
      broadcasts_(agent_count, 0),
      in_flight_(agent_count) {
  if (agent_count == 0) throw std::invalid_argument("CommBus: agent_count must be at least 1");
  check_non_negative(options.delay, "delay");
  check_non_negative(options.delay_jitter, "delay_jitter");
  if (!(options.drop_rate >= 0.0 && options.drop_rate <= 1.0))
    throw std::invalid_argument("CommBus: drop_rate must be in [0, 1], got " +
                                std::to_string(options.drop_rate));
  if (!options.clock_offsets.empty() && options.clock_offsets.size() != agent_count)
    throw std::invalid_argument("CommBus: clock_offsets must hold one offset per agent (" +
                                std::to_string(agent_count) + "), got " +
                                std::to_string(options.clock_offsets.size()));
  for (std::size_t i = 0; i < options.clock_offsets.size(); ++i)
    if (!std::isfinite(options.clock_offsets[i]))
      throw std::invalid_argument("CommBus: clock_offsets[" + std::to_string(i) +
                                  "] is not finite");
  if (!(options.range > 0.0))
    throw std::invalid_argument("CommBus: range must be > 0 m (infinity: every agent), got " +
                                std::to_string(options.range));
}

void CommBus::place_agents(const std::vector<Vec3>& positions) {
  if (positions.size() != agent_count_)
    throw std::invalid_argument("CommBus::place_agents: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(agent_count_) + " agents");
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!positions[i].allFinite())
      throw std::invalid_argument("CommBus::place_agents: agent " + std::to_string(i) +
                                  "'s position is not finite");
  positions_ = positions;
  grid_.clear();
  if (!range_limited()) return;
  double farthest = 0.0;
  for (const Vec3& position : positions_)
    farthest = std::max(farthest, position.cwiseAbs().maxCoeff());
  // Far out in cells, one cell's worth of rounding could part two neighbours: scan every pair.
  if (farthest / cell_side() > kMaxCells) return;
  for (std::size_t i = 0; i < positions_.size(); ++i) grid_.push_back({cell_of(positions_[i]), i});
  std::sort(grid_.begin(), grid_.end());
}

double CommBus::cell_side() const {
  // A hair above the range: two agents a rounded distance of `range` apart (one at -1e-17, one at
  // the range) stay in neighbouring cells.
  return options_.range * (1.0 + kCellSlack);
}

CommBus::Cell CommBus::cell_of(const Vec3& position) const {
  Cell cell{};
  for (int axis = 0; axis < 3; ++axis)
    cell[static_cast<std::size_t>(axis)] =
        static_cast<std::int64_t>(std::floor(position[axis] / cell_side()));
  return cell;
}

void CommBus::add_if_in_range(std::size_t sender, std::size_t other) {
  if (other == sender) return;
  if (range_limited() && !positions_.empty() &&
      (positions_[other] - positions_[sender]).norm() > options_.range)
    return;
  receivers_.push_back(other);
}

const std::vector<std::size_t>& CommBus::receivers_of(std::size_t sender) {
  receivers_.clear();
  if (grid_.empty()) {  // no range, no places yet, or agents too far out in cells
    for (std::size_t other = 0; other < agent_count_; ++other) add_if_in_range(sender, other);
    return receivers_;
  }
  const Cell centre = cell_of(positions_[sender]);
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const Cell cell{centre[0] + dx, centre[1] + dy, centre[2] + dz};
        auto placed = std::lower_bound(grid_.begin(), grid_.end(), Placed{cell, 0});
        for (; placed != grid_.end() && placed->cell == cell; ++placed)
          add_if_in_range(sender, placed->agent);
      }
  std::sort(receivers_.begin(), receivers_.end());
  return receivers_;
}

double CommBus::clock_offset(std::size_t agent) const {
  return options_.clock_offsets.empty() ? 0.0 : options_.clock_offsets[agent];
}

std::size_t CommBus::checked_agent(AgentIndex agent, const char* role) const {
  if (agent < 0 || static_cast<std::size_t>(agent) >= agent_count_)
    throw std::invalid_argument(std::string("CommBus: ") + role + " " + std::to_string(agent) +
                                " is not an agent index in [0, " + std::to_string(agent_count_) +
                                ")");
  return static_cast<std::size_t>(agent);
}

void CommBus::broadcast(const SharedTrajectory& message) {
  const std::size_t sender = checked_agent(message.agent, "sender");
  if (!std::isfinite(message.sent_time))
    throw std::invalid_argument("CommBus: sent_time of agent " + std::to_string(message.agent) +
                                "'s message is not finite");
  auto stamped = std::make_shared<SharedTrajectory>(message);
  stamped->sent_time = message.sent_time + clock_offset(sender);
  const std::shared_ptr<const SharedTrajectory> shared = std::move(stamped);
  const std::uint64_t sequence = next_sequence_++;
  const std::uint64_t nth = broadcasts_[sender]++;
  for (const std::size_t receiver : receivers_of(sender))
    send_copy(sender, receiver, nth, message.sent_time, sequence, shared);
}

void CommBus::send_copy(std::size_t sender, std::size_t receiver, std::uint64_t nth,
                        double sent_time, std::uint64_t sequence,
                        const std::shared_ptr<const SharedTrajectory>& message) {
  ++counts_.sent;
  const std::uint64_t pair_seed = splitmix64(splitmix64(splitmix64(seed_) ^ sender) ^ receiver);
  const double drop_draw = uniform01(pair_seed, 2 * nth);
  const double jitter_draw = uniform01(pair_seed, 2 * nth + 1);
  if (drop_draw < options_.drop_rate) {
    ++counts_.dropped;
    return;
  }
  const double arrival = sent_time + options_.delay + jitter_draw * options_.delay_jitter;
  std::vector<InFlight>& queue = in_flight_[receiver];
  queue.push_back(InFlight{arrival, sequence, message});
  std::push_heap(queue.begin(), queue.end(), ArrivesLater{});
}

std::vector<SharedTrajectory> CommBus::deliver(AgentIndex receiver, double now) {
  const std::size_t index = checked_agent(receiver, "receiver");
  std::vector<InFlight>& queue = in_flight_[index];
  if (!std::isfinite(now)) throw std::invalid_argument("CommBus::deliver: now is not finite");
  std::vector<SharedTrajectory> arrived;
  while (!queue.empty() && queue.front().arrival <= now) {
    std::pop_heap(queue.begin(), queue.end(), ArrivesLater{});
    arrived.push_back(*queue.back().message);
    arrived.back().received_time = queue.back().arrival + clock_offset(index);
    queue.pop_back();
  }
  counts_.delivered += arrived.size();
  return arrived;
}

}  // namespace foresight
