// uav_trajectory_csv(): pieces as the CSV that Crazyswarm's uav_trajectory.Trajectory.loadcsv
// reads.
//
// Line 1 is a header (loadcsv skips the first line whatever it holds, so it must be there); then
// one row per piece: the duration in s, then 8 coefficients each of x, y, z (m) and yaw (rad), in
// ascending powers of the time since the piece began. Numbers are written with 17 significant
// digits, so the file holds the doubles exactly (the upload converts them to float32 later).
#pragma once

#include <string>
#include <vector>

#include "upload_pieces.hpp"

namespace foresight::crazyswarm {

/// "duration,x^0,...,x^7,y^0,...,yaw^7": 33 columns.
std::string uav_trajectory_csv_header();

/// The header line and one row per piece of pieces[first, first + count).
std::string uav_trajectory_csv(const std::vector<UploadPiece>& pieces, std::size_t first,
                               std::size_t count);

}  // namespace foresight::crazyswarm
