#include "upload_plan.hpp"

#include <fmt/format.h>

namespace foresight::crazyswarm {
namespace {

std::string limits_text(const FirmwareLimits& limits) {
  return "memory_bytes " + std::to_string(limits.memory_bytes) + " and max_pieces " +
         std::to_string(limits.max_pieces) + " hold " + std::to_string(limits.piece_capacity()) +
         " pieces of " + std::to_string(kRawPieceBytes) + " bytes";
}

/// The continuation of a handover before piece `next`: how many pieces from `next` on it needs to
/// hold `length` s of flight (fewer when the flight ends sooner), and how long it is.
std::pair<std::size_t, double> continuation_at(const std::vector<UploadPiece>& pieces,
                                               std::size_t next, double length) {
  std::size_t count = 0;
  double covered = 0.0;
  // 1e-9 s: a continuation that ends within that of a join needs no sliver of the next piece.
  for (std::size_t i = next; i < pieces.size() && covered < length - 1e-9; ++i, ++count)
    covered += pieces[i].duration;
  return {count, std::min(covered, length)};
}

/// Segment sizes for a flight longer than the memory: each segment as long as its half holds
/// with the continuation its handover needs, none of fewer than 2 pieces. Empty when a half
/// cannot hold a segment of 2 with its continuation.
std::vector<std::size_t> double_buffered_sizes(const std::vector<UploadPiece>& pieces,
                                               std::size_t half, double continuation) {
  std::vector<std::size_t> sizes;
  const std::size_t total = pieces.size();
  for (std::size_t first = 0; first < total;) {
    std::size_t chosen = 0;
    for (std::size_t n = std::min(half, total - first); n >= 2; --n) {
      const std::size_t left = total - first - n;
      if (left == 1) continue;  // a last segment of one piece: take one piece less
      const std::size_t extra =
          left == 0 ? 0 : continuation_at(pieces, first + n, continuation).first;
      if (n + extra <= half) {
        chosen = n;
        break;
      }
    }
    if (chosen == 0) return {};
    sizes.push_back(chosen);
    first += chosen;
  }
  return sizes;
}

}  // namespace

UploadPlan plan_upload(const std::vector<UploadPiece>& pieces, double start_time,
                       const FirmwareLimits& limits, double handover_continuation) {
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
  const std::vector<std::size_t> sizes =
      plan.double_buffered ? double_buffered_sizes(pieces, static_cast<std::size_t>(per_segment),
                                                   handover_continuation)
                           : std::vector<std::size_t>{total};
  if (sizes.empty()) {
    plan.error = fmt::format(
        "the flight has {} pieces and {}: halves of {} pieces cannot hold a segment of 2 pieces "
        "and the {} s continuation of its handover",
        total, limits_text(limits), per_segment, handover_continuation);
    return plan;
  }
  std::size_t first = 0;
  double time = start_time;
  for (std::size_t size : sizes) {
    UploadSegment segment;
    const auto index = static_cast<std::int64_t>(plan.segments.size());
    segment.trajectory_id = plan.double_buffered ? index % 2 : 0;
    segment.piece_offset = plan.double_buffered ? (index % 2) * per_segment : 0;
    segment.first_piece = first;
    segment.piece_count = size;
    segment.start_time = time;
    for (std::size_t i = first; i < first + size; ++i) segment.duration += pieces[i].duration;
    if (first + size < total)
      std::tie(segment.continuation_pieces, segment.continuation) =
          continuation_at(pieces, first + size, handover_continuation);
    time += segment.duration;
    first += size;
    plan.segments.push_back(segment);
  }
  return plan;
}

std::vector<UploadPiece> stored_pieces(const std::vector<UploadPiece>& pieces,
                                       const UploadSegment& segment) {
  const std::size_t end = segment.first_piece + segment.stored_pieces();
  std::vector<UploadPiece> stored(pieces.begin() + static_cast<std::ptrdiff_t>(segment.first_piece),
                                  pieces.begin() + static_cast<std::ptrdiff_t>(end));
  if (segment.continuation_pieces > 0) {
    double before_last = 0.0;
    for (std::size_t i = segment.piece_count; i + 1 < stored.size(); ++i)
      before_last += stored[i].duration;
    stored.back().duration = segment.continuation - before_last;
  }
  return stored;
}

}  // namespace foresight::crazyswarm
