// The plots of the studies, as gnuplot scripts over the studies' CSV data (gnuplot_plot.h):
// the speed-angle family (paper Fig. 13: approach speed against approach angle for the measured
// sliding distance, the test's own angle marked), the tornado plot of a sensitivity study and the
// histogram of a reconstruction's closing speeds with its 5/50/95 percentiles.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "studies/posterior.h"
#include "studies/reconstruction.h"
#include "studies/sensitivity.h"
#include "studies/speed_for_angle.h"

namespace sideswipe::report {

/// `<dir>/<name>.png` (+ .gp, .dat): approach speed [km/h] against angle [deg], one line per
/// family, each test's own angle and speed marked. Returns a message when plotting failed.
std::optional<std::string> PlotSpeedAngleFamilies(
    const std::filesystem::path& dir, const std::string& name,
    const std::vector<studies::SpeedAngleFamily>& families);

/// `<dir>/<name>.png`: tornado plot, one panel per output, relative change [%] at the low and high
/// end of each input, direct and re-tuned bars.
std::optional<std::string> PlotTornado(const std::filesystem::path& dir, const std::string& name,
                                       const studies::SensitivityStudy& study);

/// `<dir>/<name>.png`: histogram of the solved samples' closing speed [km/h] with the 5/50/95
/// percentiles.
std::optional<std::string> PlotReconstructionHistogram(const std::filesystem::path& dir,
                                                       const std::string& name,
                                                       const studies::ReconstructResult& result);

/// `<dir>/<name>.png`: the weighted histogram of the posterior's closing speed [km/h] (each bin
/// the share of the posterior weight) with its weighted 5/50/95 percentiles.
std::optional<std::string> PlotPosteriorHistogram(const std::filesystem::path& dir,
                                                  const std::string& name,
                                                  const studies::PosteriorResult& result);

}  // namespace sideswipe::report
