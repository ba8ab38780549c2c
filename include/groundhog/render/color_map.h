#pragma once

#include <groundhog/render/image.h>

namespace groundhog::render {

/// Viridis, matplotlib's perceptually uniform colour map (van der Walt and Smith, 2015): t = 0 is dark
/// purple, 0.5 teal, 1 yellow. Its lightness rises steadily, so it reads in grey print and to colour-blind
/// eyes. Interpolated linearly between its 16 published anchor colours (#440154 .. #FDE725, evenly spaced in
/// t). t outside [0, 1] is clamped; NaN gives the colour of 0.
Bgr viridis(double t);

/// The colour of an associative strength V: viridis(V / v_max), so 0 is dark purple and v_max yellow.
/// v_max > 0 is lambda_present, 100 with the thesis's values.
Bgr v_color(double v, double v_max = 100.0);

}  // namespace groundhog::render
