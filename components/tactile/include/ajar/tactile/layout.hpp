// Cell layout of the gripper's tactile pads (Weiss DSA 9335-like, seed 000 section IV-A), the
// contract of device::msg::TactileRaw (idl/msg/device/TactileRaw.idl):
//   4 modules of 7 rows x 4 columns, pitch 3.8 mm, 112 cells;
//   module 0 = finger A upper, 1 = finger A lower, 2 = finger B upper, 3 = finger B lower;
//   cell index = module * 28 + row * 4 + column, row 0 at the fingertip.
// Module coordinates used by the moments: x = column * pitch, y = row * pitch [mm], origin at
// the centre of cell (row 0, column 0).
#pragma once

#include <cstddef>

namespace ajar::tactile {

inline constexpr std::size_t kModules = 4;
inline constexpr std::size_t kRows = 7;
inline constexpr std::size_t kColumns = 4;
inline constexpr std::size_t kCellsPerModule = kRows * kColumns;  // 28
inline constexpr std::size_t kCells = kModules * kCellsPerModule;  // 112
inline constexpr std::size_t kPairs = 2;

enum ModuleIndex : std::size_t {
  kFingerAUpper = 0,
  kFingerALower = 1,
  kFingerBUpper = 2,
  kFingerBLower = 3,
};

// Opposing pads (seed 000, eq. 10-11 and VII-C): pair 0 = (A upper, B upper), 1 = (A lower, B lower).
inline constexpr std::size_t kPairFingerA[kPairs] = {kFingerAUpper, kFingerALower};
inline constexpr std::size_t kPairFingerB[kPairs] = {kFingerBUpper, kFingerBLower};

constexpr std::size_t cell_index(std::size_t module, std::size_t row, std::size_t column) {
  return module * kCellsPerModule + row * kColumns + column;
}

constexpr bool is_finger_b(std::size_t module) {
  return module == kFingerBUpper || module == kFingerBLower;
}

}  // namespace ajar::tactile
