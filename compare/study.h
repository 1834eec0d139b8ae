#pragma once
// The study across flows (`nlgran study`): the local law fitted once on the plane-shear runs, every
// other run compared with that law, the model parameters fitted once over all walled flows and
// each flow scored with parameters fitted on the others (leave one out), one point per strip of
// every flow for the figures, and the study's findings as claims with verdicts.
//
// Kharel & Rognon, "Shear-induced diffusion in non-local granular flows": the claims and the
// numbers they quote are listed in claims(); each claim says its tolerance in its note.
#include <optional>
#include <string>
#include <vector>

#include "compare/compare_run.h"
#include "continuum/run_stress.h"
#include "core/run_data.h"
#include "core/scene.h"
#include "dem/local_law_fit.h"

namespace nlgran::compare {

struct StudyOptions {
  int cells = 400;           ///< model grid
  double wall_margin = 2.0;  ///< d: strips nearer a wall are not scored
  /// MSD-based quantities (D, onset, caging) are quoted for strips whose strain over the
  /// measurement, |shear rate| T, reaches this: below it the MSD has no diffusive window.
  double min_strain = 1.0;
  int bootstrap = 400;       ///< resamples of the strips for the errors of pooled scores
};

/// One row of the sensitivity table: the study redone with one choice changed.
struct SensitivityRow {
  std::string variant;
  std::vector<std::pair<std::string, double>> values;  ///< fits, claims and scores by name
};

struct StudyRun {
  std::string name;  ///< the scene file's stem
  Scene scene;       ///< as read; its [model] local law is replaced by the fitted one for the comparison
  RunData data;
};

/// One strip of one non-PS flow, with what the figures and claims need.
struct StripPoint {
  int flow = 0;  ///< index into StudyResult::flows
  std::size_t strip = 0;
  double y = 0, mu = 0, mu_err = 0, I = 0, I_err = 0, D = 0, D_err = 0, dv = 0, sigma_yy = 0, shear_rate = 0;
  double vx = 0, phi = 0;
  double strain = 0;         ///< |shear rate| x measured time
  double y0_distance = NAN;  ///< |y - y_0| to the nearest yield point (NaN: none)
  double onset_strain = NAN, msd_at_onset = NAN, alpha_min = NAN;  ///< the run file's onset: alpha within 0.1 of 1 from there on
  /// The crossover to diffusion as read from the study's Fig. 2d: the first lag at which the MSD
  /// reaches half of its diffusive line 2 D t (as strain |shear rate| t), and the MSD there.
  double crossover_strain = NAN, msd_at_crossover = NAN;
  bool above = false, scored = false, quoted = false, caged = false;
  bool in_study = false;  ///< a PSG or PF flow: the study's claims are about these geometries
};

struct Claim {
  Claim() = default;
  Claim(std::string id_, std::string paper_, double paper_value_)
      : id(std::move(id_)), paper(std::move(paper_)), paper_value(paper_value_) {}
  std::string id, paper;  ///< paper: the finding as the study states it
  double paper_value = NAN, ours = NAN, err = NAN;
  std::string verdict, note;  ///< reproduced | partly | not reproduced | not measured; the tolerance used
};

/// A score pooled over flows with a bootstrap error (strips resampled with replacement).
struct PooledScore {
  std::string model, quantity, layer;  ///< e.g. scaling@paper, I, below
  double rms = NAN, err = NAN;
  int strips = 0;
};

struct StudyFlow {
  std::string name, geometry;
  const StudyRun* run = nullptr;
  Scene scene;  ///< with the fitted local law
  CompareResult compare;
  std::optional<continuum::RunStress> stress;  ///< the measured stress on the model grid
  std::vector<double> yield_points;
  /// Each fitted parameter (ngf A, gradient nu, scaling A_s and B_s) fitted on the other flows,
  /// and the scores of this flow with them.
  std::vector<std::pair<std::string, double>> left_out_parameters;
  std::vector<ModelScore> left_out_scores;
  std::vector<ModelPrediction> left_out_predictions;  ///< dem-stress, parameters from the other flows
  ModelPrediction scaling_paper;                      ///< scaling with the study's A_s = 0.002, B_s = 0.03
};

struct StudyResult {
  StudyOptions options;
  // the local law from the PS runs
  std::vector<const StudyRun*> ps_runs;
  std::vector<dem::LocalLawPoint> ps_points;
  dem::LocalLawFit linear;
  dem::JopLawFit jop;
  bool use_jop = false;
  ModelParams law;  ///< the law the comparisons use (the smaller chi2/dof of the two)
  bool have_law = false;
  std::string law_note;
  std::vector<StudyFlow> flows;  ///< every non-PS run that flowed
  /// Runs that did not flow (largest I of the scored strips below 1e-5: the packing stayed
  /// static although mu exceeds mu_s somewhere), left out of everything else: name and why.
  std::vector<std::pair<std::string, std::string>> stopped;
  std::vector<StripPoint> strips;
  ScalingFit scaling_pooled;
  std::vector<CompareResult::ModelFit> pooled_fits;  ///< ngf A, gradient nu over all walled flows
  std::vector<PooledScore> pooled_scores;
  /// The predictions scored over all flows: every model on the measured stress (the scene's
  /// parameters with the fitted local law), with parameters fitted on the other flows (name@others)
  /// and scaling@paper; `honest` the ones that use nothing of a flow but its stress.
  std::vector<std::string> variants, honest_variants;
  /// "model X beats model Y" on the pooled sub-yield I score: fraction of bootstrap resamples in
  /// which X's RMS is below Y's, for every ordered pair.
  struct Beats {
    std::string x, y;
    double confidence = NAN;
  };
  std::vector<Beats> beats;
  /// The steady ngf equation on the measured fluidity g = |shear rate| / mu, strip by strip:
  /// d^2 g'' / g (central differences) against |mu - mu_s| (1 - g_loc / g); ngf says they are
  /// proportional with slope 1 / A^2. A read from that slope needs no solve and no fitted field.
  struct FluidityPoint {
    int flow = 0;
    double y = 0, curvature = 0, drive = 0;  ///< d^2 g'' / g, |mu - mu_s| (1 - g_loc / g)
    bool above = false;
  };
  std::vector<FluidityPoint> fluidity;
  double A_from_fluidity = NAN, A_from_fluidity_err = NAN;
  std::vector<Claim> claims;
  std::vector<SensitivityRow> sensitivity;  ///< filled by sensitivity()
};

/// A flow's prediction by variant name (nullptr if it has none).
const ModelPrediction* flow_prediction(const StudyFlow& flow, const std::string& variant);

/// Throws InputError naming the run when a run lacks what the study needs.
StudyResult analyse_study(const std::vector<StudyRun>& runs, const StudyOptions& options);

/// Several seeds of one flow as one run: profiles, MSD and bulk values averaged strip by strip
/// (over the strips all seeds have), errors from the scatter of the seeds (standard error of the
/// mean; with two seeds, the larger of that and the combined block errors), counts summed, wall
/// time summed; series and steadiness trends of the first seed (steady only if all are).
/// Throws InputError when the runs do not share the lags of their MSD.
RunData merge_seeds(const std::vector<const RunData*>& seeds);

/// The run with the mean pressure (sigma_xx + sigma_yy) / 2 in place of sigma_yy: mu, I and
/// sigma_yy of its profiles (and PS bulk) recomputed from it.
RunData with_mean_pressure(const RunData& data);

/// The study redone with P = mean pressure, with the statics on the measured (mean) wall
/// separation instead of the scene's H, and with wall margins of 1 and 4 d: the fitted parameters,
/// the key claims, the leave-one-out sub-yield scores and the statics' scores of each, beside the
/// baseline.
std::vector<SensitivityRow> sensitivity(const std::vector<StudyRun>& runs, const StudyResult& baseline);

}  // namespace nlgran::compare
