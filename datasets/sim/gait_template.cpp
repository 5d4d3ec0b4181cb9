#include "datasets/sim/gait_template.hpp"

namespace pdr::datasets::sim {

// Control points; see gait_template.hpp for how they were fitted.
const GaitTemplate kRealGaitTemplate{
    // yaw [deg]
    {0.00,  0.00,  0.00,  -0.03, -0.07, -0.12,  -0.19,  -0.28,  -0.40,  -0.56,  -0.76,  -1.01,  -1.30,  -1.63,  -2.01,
     -2.45, -3.01, -3.80, -4.86, -8.69, -16.12, -31.77, -40.23, -36.99, -33.77, -27.02, -21.32, -17.21, -13.76, -11.03,
     -9.40, -7.66, -4.64, -3.23, -3.03, -3.85,  0.69,   0.43,   0.11,   -0.04,  0.00,   0.00,   0.00},
    // pitch [deg], toe down positive; the return from heel strike (points 35-39) made faster by
    // hand: the median at each phase smooths the per-stride loading peak (real 182-239 deg/s)
    {0.00, 0.00,  0.00,   0.59,   1.27,   1.78,   2.20,   2.61,  3.02,  3.44,  3.89,  4.37,  4.90,  5.56,  6.59,
     8.42, 11.68, 16.93,  24.39,  37.23,  49.28,  58.44,  55.76, 51.91, 48.87, 44.77, 38.37, 29.50, 20.00, 10.00,
     0.80, -8.00, -16.50, -22.00, -22.16, -19.50, -12.50, -6.50, -2.80, -0.80, 0.00,  0.00,  0.00},
    // roll [deg]
    {0.00,  0.00,  0.00,  -0.36, -0.83, -1.24,  -1.62,  -2.00,  -2.37,  -2.69,  -2.95,  -3.19,  -3.47,  -3.80, -4.13,
     -4.34, -4.41, -4.41, -4.34, -8.91, -13.92, -32.04, -40.30, -38.68, -34.86, -28.46, -20.68, -14.90, -9.48, -4.59,
     0.43,  4.48,  8.45,  11.61, 13.14, 11.80,  3.73,   3.82,   3.03,   1.45,   0.00,   0.00,   0.00},
    // progression [1]: the real median 9IEZ (ZUPT) horizontal path along the step, less the
    // heel and toe levers' part, held at 0 until toe-off; from point 29 on the landing is eased
    // by hand (the ZUPT path's sharp stop gave twice the real walks' -2 g clipping in late swing)
    {0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000,
     0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.0050, 0.0251,
     0.0739, 0.1351, 0.2006, 0.2757, 0.3596, 0.4502, 0.5419, 0.6318, 0.7192, 0.8022, 0.8725,
     0.9250, 0.9600, 0.9800, 0.9905, 0.9958, 0.9988, 1.0000, 1.0000, 1.0000, 1.0000},
};

}  // namespace pdr::datasets::sim
