// The Garcia's IR range finders (Sharp GP2D12 type) as reported by the Garcia API, in metres.
// Pure maths, no MuJoCo. `true_distance` is measured from the sensor face (the ranger site)
// along its axis to the first surface, or < 0 when nothing is within the ray length.
//  - nothing within max_range (18 in = 0.4572 m): reads 0, as the Garcia API does;
//  - min_range (4 in = 0.1016 m) .. max_range: the distance plus seeded Gaussian noise whose
//    standard deviation grows with the square of the distance (noise_sd at 0.30 m);
//  - below min_range the real sensor's output folds back (the voltage falls again as the
//    object gets closer), so a near object looks farther away: modelled as
//    reading = min_range^2 / d (plus noise); once that exceeds max_range it reads 0. So
//    readings below 4 in are never reported and a very close object can look absent.
#pragma once

#include <algorithm>

#include "core/rng.h"

namespace garcia {

struct IrModel {
  double min_range = 0.1016;  // 4 in: below this the reading folds back (unreliable)
  double max_range = 0.4572;  // 18 in: beyond this the reading is 0
  double noise_sd = 0.002;    // noise standard deviation at 0.30 m, metres (estimate)

  // The reported reading for a true distance (< 0: no surface within the ray).
  double reading(double true_distance, Rng& rng) const {
    if (true_distance < 0) return 0;
    double d = true_distance;
    if (d < min_range) d = min_range * min_range / std::max(d, 1e-6);  // fold-back
    if (d > max_range) return 0;
    const double sd = noise_sd * (d / 0.30) * (d / 0.30);
    const double r = d + rng.normal(0.0, sd);
    return std::clamp(r, min_range, max_range);
  }
};

}  // namespace garcia
