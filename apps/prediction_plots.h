#pragma once
// The figures of `nlgran predict --plots DIR`: every model's I(y), D(y) and the stress it was
// given (beside the DEM when the stress came from a run), the convergence table as error against
// grid and against run time (--convergence), and g(y, t) of a transient (--transient).
#include <vector>

#include "apps/plot_script.h"
#include "core/prediction_data.h"
#include "core/run_data.h"

namespace nlgran::apps {

/// `dem`: the run's profiles (nullptr when the stress did not come from a run).
void draw_prediction_figures(plot::Figures& F, const std::vector<ModelPrediction>& predictions,
                             const std::vector<ConvergenceRow>& convergence, const ProfileTable* dem);

}  // namespace nlgran::apps
