// UploadPlan and plan_upload(): how a flight's pieces go into a Crazyflie's trajectory memory.
//
// A flight whose pieces all fit in memory at once is one trajectory: id 0 at piece offset 0. A
// longer one is split into segments flown one after the other, in two halves of the memory used
// in turn (double buffering): segment k has id k % 2 and piece offset (k % 2) * half, so segment
// k + 1 is already in memory when segment k ends, and segment k + 2 is uploaded while k + 1 flies
// (into the half that k used). Every segment has at least 2 pieces (Crazyswarm's CSV reader needs
// 2 rows): a last segment of one piece is made of the previous segment's last piece and it.
// Offsets are piece indices, as Crazyswarm's uploadTrajectory(trajectoryId, pieceOffset, ...)
// takes them (the byte offset is 132 times that). Every segment is started with relative=False:
// the pieces are in world coordinates.
//
// Handover. The firmware starts a trajectory when the start command arrives and, once past its
// last piece, holds the last position with zero velocity. So that segment k + 1 may start late
// without that stop, segment k stores after its own pieces a continuation: the flight's next
// `handover_continuation` seconds (the next segment's first pieces, the last one cut there).
// Started late by d_{k+1} while segment k was started late by d_k (either negative when early),
// the Crazyflie flies the planned path delayed by d_k until the handover and by d_{k+1} after it,
// and never stops mid-flight while d_{k+1} - d_k <= the continuation: with starts within
// +-B of their planned instants, a continuation of 2 B. A segment and its continuation fit in its
// memory half.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "firmware_limits.hpp"
#include "upload_pieces.hpp"

namespace foresight::crazyswarm {

struct UploadSegment {
  std::int64_t trajectory_id = 0;
  std::int64_t piece_offset = 0;  ///< in pieces
  std::size_t first_piece = 0;    ///< index into the flight's pieces
  std::size_t piece_count = 0;
  double start_time = 0.0;              ///< run time at which the segment starts
  double duration = 0.0;                ///< s until the next segment's planned start (the handover)
  std::size_t continuation_pieces = 0;  ///< stored after the segment's own pieces
  double continuation = 0.0;            ///< s of flight they hold past the handover
  std::size_t stored_pieces() const { return piece_count + continuation_pieces; }
  std::int64_t bytes() const { return static_cast<std::int64_t>(stored_pieces()) * kRawPieceBytes; }
};

struct UploadPlan {
  std::vector<UploadSegment> segments;  ///< empty when `error` is set
  bool double_buffered = false;         ///< segments alternate between the two memory halves
  std::string error;
};

/// The segments of `pieces` (starting at run time `start_time`) under `limits`, each but the last
/// with a continuation of `handover_continuation` s (less where the flight ends sooner). Fails with
/// an error naming the limit when the memory cannot hold 2 pieces, or halves of at least 3 pieces
/// with room for a segment of 2 and its continuation for a flight longer than the memory, or when
/// there are fewer ids than the plan uses.
UploadPlan plan_upload(const std::vector<UploadPiece>& pieces, double start_time,
                       const FirmwareLimits& limits, double handover_continuation = 0.0);

/// What `segment` stores, in order: its own pieces, then its continuation (the last piece cut at
/// the continuation's end).
std::vector<UploadPiece> stored_pieces(const std::vector<UploadPiece>& pieces,
                                       const UploadSegment& segment);

}  // namespace foresight::crazyswarm
