#pragma once
// A stress profile from outside nlgran (another DEM code, an experiment, a finite-element model),
// the input of `nlgran predict SCENE --stress FILE`:
//   CSV with a header line naming the columns: y,sigma_xy,sigma_yy  or  y,mu,pressure
//     (any order, other columns ignored, '#' lines skipped; pressure means sigma_yy, the normal
//     stress on planes of constant y; sigma_xy and mu may be signed: the sign of sigma_xy sets the
//     direction of the velocity, dvx/dy having the sign of -sigma_xy; an unsigned mu is sigma_xy >= 0);
//   HDF5 with the datasets /y and /sigma_xy, /sigma_yy (or /mu, /pressure), all of one length.
// y strictly increasing, at least 3 rows, every value finite, sigma_yy > 0; the profile's ends
// are the walls. Units: those of the scene (d, and its pressure unit).
#include <string>
#include <vector>

namespace nlgran {

struct GivenStress {
  std::vector<double> y, sigma_xy, sigma_yy;
};

/// Throws InputError naming the file, the line or dataset and what is wrong.
GivenStress read_stress_file(const std::string& path);

}  // namespace nlgran
