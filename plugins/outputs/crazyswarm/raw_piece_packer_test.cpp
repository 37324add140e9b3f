// The raw piece packer: the bytes, decoded here independently and evaluated with the SDK's own
// Trajectory evaluator, fly the CSV's motion within float32 tolerance (1e-4 m, 1e-3 m/s,
// 1e-2 m/s^2, the tolerances measured between the firmware's float32 evaluator and
// uav_trajectory.py).
#include "raw_piece_packer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "crazyswarm_test_support.hpp"
#include "uav_trajectory_csv.hpp"
#include "upload_pieces.hpp"

namespace foresight::crazyswarm {
namespace {

using ::testing::HasSubstr;

float float32_at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  const std::uint32_t bits = static_cast<std::uint32_t>(bytes.at(offset)) |
                             static_cast<std::uint32_t>(bytes.at(offset + 1)) << 8 |
                             static_cast<std::uint32_t>(bytes.at(offset + 2)) << 16 |
                             static_cast<std::uint32_t>(bytes.at(offset + 3)) << 24;
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// The firmware's struct poly4d { float p[4][8]; float duration; } back to back, as an SDK
/// trajectory starting at 0.
Trajectory decode_raw_pieces(const std::vector<std::uint8_t>& bytes) {
  std::vector<TrajectoryPiece> pieces;
  double start = 0.0;
  for (std::size_t base = 0; base < bytes.size(); base += 132) {
    TrajectoryPiece piece;
    for (int axis = 0; axis < 4; ++axis)
      for (int k = 0; k < 8; ++k) {
        const double value = float32_at(bytes, base + static_cast<std::size_t>(4 * (8 * axis + k)));
        if (axis < 3)
          piece.position(axis, k) = value;
        else
          piece.yaw(k) = value;
      }
    piece.start_time = start;
    piece.duration = float32_at(bytes, base + 128);
    start += piece.duration;
    pieces.push_back(piece);
  }
  return Trajectory(pieces);
}

TEST(RawPiecePacker, PackedBytesFlyTheCsvWithinFloat32Tolerance) {
  // A flight through a 6 m arena at up to about 1 m/s: coefficients of the size a real flight has.
  const testing::Cubic cubic;
  const UploadPieces upload = upload_pieces(testing::cubic_in_pieces(cubic, 0.0, 12, 0.7));
  ASSERT_TRUE(upload.error.empty());
  const PackedPieces packed = pack_raw_pieces(upload.pieces, 0, upload.pieces.size());
  ASSERT_TRUE(packed.error.empty()) << packed.error;
  ASSERT_EQ(packed.bytes.size(), 12u * 132u);

  const Trajectory firmware = decode_raw_pieces(packed.bytes);
  const testing::CsvFile csv =
      testing::read_uav_trajectory_csv(uav_trajectory_csv(upload.pieces, 0, upload.pieces.size()));
  ASSERT_NEAR(firmware.end_time(), csv.duration(), 1e-5);
  const double end = std::min(firmware.end_time(), csv.duration());
  for (double t = 0.0; t <= end; t += 0.01) {
    SCOPED_TRACE(t);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(firmware.position(t)(axis), csv.value(t, axis, 0), 1e-4);
      EXPECT_NEAR(firmware.derivative(t, 1)(axis), csv.value(t, axis, 1), 1e-3);
      EXPECT_NEAR(firmware.derivative(t, 2)(axis), csv.value(t, axis, 2), 1e-2);
    }
    EXPECT_NEAR(firmware.at(t).yaw, csv.value(t, 3, 0), 1e-4);
  }
}

TEST(RawPiecePacker, TheLayoutIsXYZYawCoefficientsThenTheDurationLast) {
  UploadPiece piece;
  piece.duration = 0.75;
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 8; ++k) piece.coefficients(row, k) = 10.0 * row + k;  // exact in float32
  const PackedPieces packed = pack_raw_pieces({piece, piece}, 1, 1);
  ASSERT_EQ(packed.bytes.size(), 132u);
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 8; ++k)
      EXPECT_EQ(float32_at(packed.bytes, static_cast<std::size_t>(4 * (8 * row + k))),
                static_cast<float>(10 * row + k));
  EXPECT_EQ(float32_at(packed.bytes, 128), 0.75f);
  // Little-endian: 0.75f is 0x3F400000.
  EXPECT_EQ(packed.bytes[128], 0x00);
  EXPECT_EQ(packed.bytes[130], 0x40);
  EXPECT_EQ(packed.bytes[131], 0x3F);
}

TEST(RawPiecePacker, ACoefficientBeyondFloat32IsRefused) {
  UploadPiece piece;
  piece.duration = 1.0;
  piece.coefficients(2, 7) = 1e39;
  const PackedPieces packed = pack_raw_pieces({piece}, 0, 1);
  EXPECT_TRUE(packed.bytes.empty());
  EXPECT_THAT(packed.error, HasSubstr("not a finite float32"));
}

}  // namespace
}  // namespace foresight::crazyswarm
