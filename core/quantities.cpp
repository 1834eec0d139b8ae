#include "core/quantities.h"

#include <map>

namespace nlgran {

const char* const kUnitSystem =
    "d = mean grain diameter; rho = 1 (2D grain density, mass per area); P = the pressure unit "
    "(the wall pressure P_w; inclined plane: rho g d); t_i = d sqrt(rho/P) (inertial time). "
    "Stresses are positive in compression; y is across the flow, x along it.";

namespace {
using Table = std::map<std::string, Quantity>;

// Profiles (per strip; PS bulk: the whole cell) of the run file.
const Table& profile_table() {
  static const Table t = {
      {"y", {"d", "strip centre: distance from the bottom wall line (walled flows), from the free-surface "
                  "base (inclined plane) or height in the periodic cell (PS)"}},
      {"phi", {"1", "packing fraction: grain area inside the strip / strip area"}},
      {"vx", {"d/t_i", "grain-averaged x velocity (mean momentum / mass) of the grains in the strip"}},
      {"vx_transport", {"d/t_i", "transport x velocity: mean x displacement of the grains crossing the strip per "
                                 "sampling interval / interval (sets shear_rate)"}},
      {"shear_rate", {"1/t_i", "d vx_transport / dy by least squares over the strip and its neighbours "
                               "(measure.shear_rate_strips)"}},
      {"sigma_xx", {"P", "stress xx, contact + kinetic (compression positive)"}},
      {"sigma_xy", {"P", "shear stress xy, contact + kinetic (signed)"}},
      {"sigma_yy", {"P", "normal stress yy, contact + kinetic (compression positive)"}},
      {"mu", {"1", "stress ratio |sigma_xy| / sigma_yy of the contact + kinetic stress"}},
      {"inertial_number", {"1", "inertial number I = |shear_rate| d sqrt(rho / sigma_yy)"}},
      {"dv", {"d/t_i", "velocity fluctuation sqrt(<|v - vbar(y)|^2>) about the local mean profile"}},
      {"dvx", {"d/t_i", "x velocity fluctuation about the local mean profile"}},
      {"dvy", {"d/t_i", "y velocity fluctuation"}},
      {"diffusivity", {"d^2/t_i", "diffusivity D across the flow: MSD_y = 2 D t fitted in the diffusive window "
                                  "(NaN where there is none: see diffusive)"}},
      {"diffusive", {"1", "1 where the strip's MSD has a diffusive window (diffusivity measured), else 0"}},
      {"caged", {"1", "1 where the strip's local MSD exponent dips significantly below measure.caging_alpha "
                      "before the diffusive regime (a caging plateau), else 0"}},
      {"alpha_min", {"1", "smallest local exponent d ln MSD / d ln t of the strip's MSD before diffusion"}},
      {"diffusivity_t_min", {"t_i", "start of the diffusive window of the MSD fit"}},
      {"diffusivity_t_max", {"t_i", "end of the diffusive window of the MSD fit"}},
      {"diffusion_onset_time", {"t_i", "lag at which the MSD reaches half of 2 D t (crossover to diffusion)"}},
      {"diffusion_onset_strain", {"1", "diffusion_onset_time x |shear_rate|: strain at the crossover to diffusion"}},
      {"msd_trusted_until", {"t_i", "largest lag of the MSD with enough independent intervals to be trusted"}},
      {"cage_escape_rate", {"1/t_i", "cage escapes per grain per unit time (measure.cage_events)"}},
  };
  return t;
}

const Table& series_table() {
  static const Table t = {
      {"t", {"t_i", "time since the start of the run (packing and warm-up included); the series cover the measurement"}},
      {"height", {"d", "height of the periodic cell (PS, under constant pressure)"}},
      {"sigma_yy", {"P", "normal stress yy of the cell, contact + kinetic"}},
      {"mu_contact", {"1", "contact shear stress |sigma_xy^contact| / sigma_yy (contact + kinetic): "
                           "not the profiles' mu, which includes the kinetic shear stress"}},
      {"kinetic_energy", {"P d^2", "kinetic energy (translation + rotation) of all flowing grains, per unit depth"}},
      {"contacts_per_grain", {"1", "mean number of contacts per flowing grain"}},
      {"top_wall_y", {"d", "position of the top wall line"}},
      {"bottom_wall_y", {"d", "position of the bottom wall line"}},
      {"separation", {"d", "distance between the wall lines"}},
      {"top_wall_normal_stress", {"P", "normal force on the top wall / length"}},
      {"top_wall_stress_ratio", {"1", "|tangential / normal| force on the top wall"}},
      {"bottom_wall_normal_stress", {"P", "normal force on the bottom wall / length"}},
      {"bottom_wall_stress_ratio", {"1", "|tangential / normal| force on the bottom wall"}},
      {"mean_vx", {"d/t_i", "mean x velocity of the flowing grains"}},
      {"surface", {"d", "height of the free surface above the base"}},
      {"base_normal_stress", {"P", "normal force on the base / length"}},
      {"base_stress_ratio", {"1", "|tangential / normal| force on the base"}},
  };
  return t;
}

const Table& msd_table() {
  static const Table t = {
      {"t", {"t_i", "lag of the mean square displacement (log-spaced)"}},
      {"value", {"d^2", "mean square y displacement [strip of origin x lag], over random origins"}},
      {"count", {"count", "grain-origin pairs behind each MSD value [strip x lag]"}},
      {"alpha", {"1", "local exponent d ln MSD / d ln t [strip x lag]"}},
      {"alpha_err", {"1", "standard error of alpha from the origin groups [strip x lag]"}},
      {"bulk_value", {"d^2", "mean square y displacement of all grains [lag]"}},
      {"bulk_count", {"count", "grain-origin pairs behind each bulk MSD value [lag]"}},
  };
  return t;
}

const Table& other_table() {
  static const Table t = {
      {"trajectory/t", {"t_i", "time of each frame"}},
      {"trajectory/x", {"d", "x of every grain [frame x grain id], wrapped into [0, L)"}},
      {"trajectory/y", {"d", "y of every grain [frame x grain id], from the profile origin"}},
      {"trajectory/vx", {"d/t_i", "x velocity of every grain [frame x grain id]"}},
      {"trajectory/vy", {"d/t_i", "y velocity of every grain [frame x grain id]"}},
      {"trajectory/omega", {"1/t_i", "spin of every grain [frame x grain id], counter-clockwise"}},
      {"trajectory/diameter", {"d", "diameter of every grain [grain id]"}},
      {"trajectory/kind", {"1", "0 flowing grain, 1 bottom-wall (or base) grain, 2 top-wall grain [grain id]"}},
      {"trajectory/height", {"d", "cell height of each frame (plane shear: periodic in y over [0, height))"}},
      {"events/t", {"t_i", "time of each cage escape"}},
      {"events/grain", {"1", "id of the grain that escaped"}},
      {"events/y", {"d", "y of the escape"}},
  };
  return t;
}

const Table& prediction_table() {
  static const Table t = {
      {"y", {"d", "node position across the flow, from the bottom wall (PS: in the cell)"}},
      {"mu", {"1", "stress ratio |sigma_xy| / pressure the model was given"}},
      {"pressure", {"P", "normal stress sigma_yy the model was given (the run's sigma_yy)"}},
      {"shear_rate", {"1/t_i", "predicted shear rate dvx/dy (magnitude)"}},
      {"inertial_number", {"1", "predicted inertial number I = shear_rate d sqrt(rho / pressure)"}},
      {"vx", {"d/t_i", "predicted x velocity: the signed shear rate integrated from the first node"}},
      {"diffusivity", {"d^2/t_i", "predicted diffusivity D = diffusivity_coefficient d^2 shear_rate ([model] diffusivity_coefficient)"}},
      {"diffusivity_dv", {"d^2/t_i", "predicted diffusivity D = 0.1 dv d above yield (dv of the run), d^2 rule below"}},
      {"fluidity", {"1/t_i", "granular fluidity g = shear_rate / mu"}},
  };
  return t;
}

const Table& convergence_table() {
  static const Table t = {
      {"grid", {"count", "cells of the grid"}},
      {"runtime_seconds", {"s", "wall time per solve on that grid"}},
      {"error", {"1", "max |shear_rate - reference| / max |reference| (reference: analytic, else the finest grid)"}},
      {"order", {"1", "observed order log2(error(N/2) / error(N))"}},
  };
  return t;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::optional<Quantity> lookup(const Table& t, const std::string& name) {
  const auto it = t.find(name);
  if (it == t.end()) return std::nullopt;
  return it->second;
}

/// `name` or its `_err` / `_count` companion.
std::optional<Quantity> with_companions(const Table& t, const std::string& name) {
  if (auto q = lookup(t, name)) return q;
  if (ends_with(name, "_err"))
    if (auto q = lookup(t, name.substr(0, name.size() - 4)))
      return Quantity{q->units, "standard error (block averaging) of " + name.substr(0, name.size() - 4)};
  if (ends_with(name, "_count"))
    if (auto q = lookup(t, name.substr(0, name.size() - 6)))
      return Quantity{"count", "samples behind " + name.substr(0, name.size() - 6) +
                                   " (grain-samples; grain-origins for the MSD columns)"};
  return std::nullopt;
}
}  // namespace

std::optional<Quantity> run_quantity(const std::string& group, const std::string& name) {
  if (group == "profiles" || group == "bulk") return with_companions(profile_table(), name);
  if (group == "series") return lookup(series_table(), name);
  if (group == "msd") return lookup(msd_table(), name);
  return lookup(other_table(), group + "/" + name);
}

std::optional<Quantity> prediction_quantity(const std::string& group, const std::string& name) {
  if (group == "models") return lookup(prediction_table(), name);
  if (group == "transient") {
    if (name == "t") return Quantity{"t_i", "time of each saved fluidity profile"};
    if (name == "fluidity") return Quantity{"1/t_i", "granular fluidity [time x node]"};
    return std::nullopt;
  }
  if (group == "convergence") return lookup(convergence_table(), name);
  return std::nullopt;
}

bool is_flag_column(const std::string& name) { return name == "diffusive" || name == "caged"; }

}  // namespace nlgran
