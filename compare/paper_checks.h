#pragma once
// The study's checks on a DEM run (Kharel & Rognon; docs/reference.md, "Compare and report"), over
// the scored strips:
//   D / (d^2 shear rate) above and below yield (medians), D / (dv d) above yield (median),
//   the log-log slopes of dv t_i / d against I at low (I < 1e-2) and high I (t_i = d sqrt(rho /
//   sigma_yy) of the strip; the study finds ~0 below yield and ~1 at high I), the fraction of
//   caged strips below and above yield, and mu_0 from where caging starts (midway between the
//   largest mu of a caged strip and the smallest mu above it of a strip that is not caged), and
//   with cage-escape events recorded, the medians of nu / shear rate below and above yield.
// Values are NaN where a check has no strips.
#include <map>
#include <string>

#include "compare/score.h"

namespace nlgran::compare {

struct PaperChecks {
  std::map<std::string, double> values;
  std::map<std::string, int> strips;
};

PaperChecks paper_checks(const ProfileTable& dem, const ScoreOptions& options);

}  // namespace nlgran::compare
