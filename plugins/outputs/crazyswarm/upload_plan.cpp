#include "upload_plan.hpp"

namespace foresight::crazyswarm {
namespace {

std::string limits_text(const FirmwareLimits& limits) {
  return "memory_bytes " + std::to_string(limits.memory_bytes) + " and max_pieces " +
         std::to_string(limits.max_pieces) + " hold " + std::to_string(limits.piece_capacity()) +
         " pieces of " + std::to_string(kRawPieceBytes) + " bytes";
}

/// Segment sizes of at most `per_segment` pieces covering `total`, none of fewer than 2.
std::vector<std::size_t> segment_sizes(std::size_t total, std::size_t per_segment) {
  std::vector<std::size_t> sizes;
  for (std::size_t left = total; left > 0;) {
    const std::size_t size = left < per_segment ? left : per_segment;
    sizes.push_back(size);
    left -= size;
  }
  if (sizes.size() > 1 && sizes.back() == 1) {
    --sizes[sizes.size() - 2];
    ++sizes.back();
  }
  return sizes;
}

}  // namespace

UploadPlan plan_upload(const std::vector<UploadPiece>& pieces, double start_time,
                       const FirmwareLimits& limits) {
  UploadPlan plan;
  const std::int64_t capacity = limits.piece_capacity();
  if (capacity < 2) {
    plan.error = limits_text(limits) + ": a trajectory needs at least 2";
    return plan;
  }
  const auto total = pieces.size();
  plan.double_buffered = static_cast<std::int64_t>(total) > capacity;
  const std::int64_t per_segment = plan.double_buffered ? capacity / 2 : capacity;
  if (plan.double_buffered && per_segment < 3) {
    // Halves of 2 pieces would leave a last segment of 1 that cannot borrow a piece.
    plan.error = "the flight has " + std::to_string(total) + " pieces and " + limits_text(limits) +
                 ": a flight longer than the memory needs two halves of at least 3 pieces each";
    return plan;
  }
  const std::int64_t ids_needed = plan.double_buffered ? 2 : 1;
  if (limits.trajectory_ids < ids_needed) {
    plan.error = "trajectory_ids " + std::to_string(limits.trajectory_ids) +
                 ": the upload plan uses ids 0.." + std::to_string(ids_needed - 1);
    return plan;
  }
  std::size_t first = 0;
  double time = start_time;
  for (std::size_t size : segment_sizes(total, static_cast<std::size_t>(per_segment))) {
    UploadSegment segment;
    const auto index = static_cast<std::int64_t>(plan.segments.size());
    segment.trajectory_id = plan.double_buffered ? index % 2 : 0;
    segment.piece_offset = plan.double_buffered ? (index % 2) * per_segment : 0;
    segment.first_piece = first;
    segment.piece_count = size;
    segment.start_time = time;
    for (std::size_t i = first; i < first + size; ++i) segment.duration += pieces[i].duration;
    time += segment.duration;
    first += size;
    plan.segments.push_back(segment);
  }
  return plan;
}

}  // namespace foresight::crazyswarm
