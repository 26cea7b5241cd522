// A small valid case (2D, N = 400, a weak well, to tau = 2) for the tests of comparisons/.
#pragma once

inline constexpr const char* small_case_text = R"([system]
dimension = 2
particles = 400
packing_fraction = 0.05
restitution = 0.9
[potential]
phi = -1e-3
[run]
stop_tau = 2.0
[output]
snapshots_tau = [0, 1.5]
)";
