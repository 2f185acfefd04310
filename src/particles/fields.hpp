// The data contract (ARCHITECTURE.md section 3): the names of per-particle arrays and of the
// state scalars. Every layer (core, VTK, Python, files) uses these strings and no others.
#pragma once

namespace isph2::field {

// Per-particle arrays.
inline constexpr const char* position = "position";         // 2 components [m]
inline constexpr const char* velocity = "velocity";         // 2 components [m/s]
inline constexpr const char* pressure = "pressure";         // [Pa]
inline constexpr const char* density = "density";           // [kg/m^3]
inline constexpr const char* volume = "volume";             // [m^2] (2D)
inline constexpr const char* mass = "mass";                 // [kg/m] (2D)
inline constexpr const char* kind = "kind";                 // isph2::Kind as an integer
inline constexpr const char* free_surface = "free_surface"; // 0/1
inline constexpr const char* det_L = "det_L";               // det of the moment matrix
inline constexpr const char* lambda_min = "lambda_min";     // smallest eigenvalue of L
inline constexpr const char* surface_normal = "surface_normal"; // 2 components, unit or 0

// State scalars.
inline constexpr const char* time = "time"; // [s]
inline constexpr const char* step = "step"; // step counter
inline constexpr const char* dt = "dt";     // [s]

} // namespace isph2::field
