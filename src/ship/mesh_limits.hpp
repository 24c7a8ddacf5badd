#pragma once
// Limits on hull files, checked before anything is allocated, so a corrupt header or a file in
// the wrong units is refused with a message instead of exhausting memory or overflowing.
#include <cstddef>
#include <cstdint>

namespace periship::ship {

// At most this many triangles in a hull file. The paper's full-scale container hull at 1 m
// triangles has 14,426 and the finest model hull of the tests 6,380; the ship-ice contact
// bins every triangle, so two million is far beyond any useful hull and still fits in memory
// (a binary STL of 2e6 triangles is 100 MB).
inline constexpr std::size_t kMaxHullTriangles = 2'000'000;
// At most this many bytes in a hull file: room for kMaxHullTriangles as ASCII STL written with
// 17 digits (about 250 bytes a facet).
inline constexpr std::uintmax_t kMaxHullFileBytes = std::uintmax_t{512} << 20;  // 512 MiB
// At most this magnitude of a coordinate in the file's own units. A hull in metres or in
// millimetres never comes near it; beyond it volumes and areas lose their precision (and
// float32 overflow shows up as 3e38).
inline constexpr double kMaxHullCoordinate = 1e9;

}  // namespace periship::ship
