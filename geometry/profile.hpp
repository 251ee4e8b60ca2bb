#pragma once
// A longitudinal-level profile z(x) of one rail, and the operations every other geometry function
// builds on: interpolation, resampling to a uniform step, removal of mean and trend.
//
// Sign convention (all of trackdyn): vertical quantities are positive DOWNWARD. A dip in the rail
// is a positive z; the paper's cosine defect n = (a/2)(1 - cos(2 pi x / lambda)) is positive.
// Units: x [m] along the track, strictly increasing; z [m].
#include <cstddef>
#include <vector>

namespace trackdyn::geometry {

struct Profile {
    std::vector<double> x; // [m], strictly increasing
    std::vector<double> z; // [m], positive down
};

// Throws std::invalid_argument unless x and z have the same size, at least `min_points` points,
// finite values, and strictly increasing x.
void check_profile(const Profile& p, std::size_t min_points = 4);

// z at x by a piecewise cubic Hermite interpolant whose node slopes are the three-point
// (quadratic-exact) finite differences on the possibly non-uniform grid: C1, local (O(log n) per
// call, no set-up), exact for quadratics. Outside [x.front(), x.back()] (beyond a tolerance of
// 1e-9 of the span) it throws std::out_of_range naming x and the range: a profile never
// silently extends itself (use a longer profile). Needs at least 3 points.
double profile_at(const Profile& p, double x);

// Samples p at x0 + k dx, k = 0..n-1, with x0 = p.x.front() and the last point at or before
// p.x.back(). dx > 0 [m]. No anti-alias filter: resampling to a step coarser than the data's
// shortest wavelength of interest / 2 aliases (check the data first).
Profile resample_uniform(const Profile& p, double dx);

// Removes the least-squares straight line a + b x (mean and trend). Works on any spacing.
Profile detrend(const Profile& p);

// True when the spacing is uniform to 1e-6 relative; `dx` receives the mean step.
bool is_uniform(const Profile& p, double* dx = nullptr);

} // namespace trackdyn::geometry
