#include "run/equilibria_metadata.hpp"

#include <algorithm>

#include "analysis/equilibria.hpp"
#include "io/table.hpp"
#include "run/metadata.hpp"

namespace dsdsa::run {

std::vector<std::string> equilibriaMetadata(const EquilibriaRun& r, const io::SpacecraftFile& f) {
  std::vector<std::string> m = metadataHeader("dsdsa-equilibria", f);
  std::string opts = "options: --at-minute " + io::formatNumber(r.at_minute) + " --starts " +
                     std::to_string(r.starts) + " --seed " + std::to_string(r.seed) +
                     " --free-start " + (r.random_free_angles ? "random" : "nominal") +
                     (r.stable_only ? " --stable-only" : " --all") +
                     (r.nominal ? " --nominal" : "") + (r.periodic ? " --periodic" : "") +
                     setOptions(r.sets);
  for (const std::string& c : r.chart) opts += " --chart " + io::escapeText(c);
  m.push_back(opts);
  m.push_back("frozen at t = " + io::formatNumber(r.at_minute) +
              " min: every prescribed slew and length held at its value then; circular orbit, all "
              "rates zero");
  return m;
}

std::vector<std::string> searchColumnNotes() {
  return {
      "orientation: the body axes along the orbital axes (X local vertical, Y along-track, Z "
      "orbit normal)",
      "chart: reference orientation A_s the angles are measured from (A = A_s A_B(yaw, roll, "
      "pitch))",
      "Ve_kgm2 = (V - T0)/n^2; k_eig*: eigenvalues of K = Hessian of Ve; freq*_cpo: cycles per "
      "orbit",
      "k_verdict: stable (K positive definite, Liapunov; sufficient) | indefinite | semidefinite",
      "linear_verdict: eigenvalues of M q'' + G q' + K q = 0: stable (all imaginary) | unstable | "
      "marginal"};
}

std::string timeLine(double seconds, int threads) {
  return "time: " + io::formatNumber(seconds) + " s on " + std::to_string(threads) +
         (threads == 1 ? " thread" : " threads") + " (--jobs; the output is the same for any)";
}

std::string numberCell(double v) { return io::formatCell(v == 0.0 ? 0.0 : v); }

std::string orientationCell(const Eigen::Matrix3d& A) {
  std::string s = analysis::orientationName(A);
  std::replace(s.begin(), s.end(), ' ', ',');
  return s;
}

}  // namespace dsdsa::run
