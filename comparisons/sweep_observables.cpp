// Kinetic-energy bumps per point and kurtosis collapse per phi family (sweep_observables.hpp).
#include "comparisons/sweep_observables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>

#include "comparisons/kurtosis_collapse.hpp"

namespace freecool::comparisons {

std::vector<std::vector<std::size_t>> phi_families(const std::vector<SweepPoint>& points) {
  using Key = std::tuple<int, double, double, double, std::int64_t, int, std::uint64_t>;
  std::map<Key, std::vector<std::size_t>> members;
  std::vector<Key> order;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (p.phi == 0.0) continue;
    const Key key{p.phi < 0.0 ? -1 : 1, p.restitution, p.width, p.packing_fraction,
                  p.particles,          p.dimension,   p.seed};
    if (members[key].empty()) order.push_back(key);
    members[key].push_back(i);
  }
  std::vector<std::vector<std::size_t>> families;
  for (const auto& key : order) {
    auto family = members[key];
    if (family.size() < 2) continue;
    std::stable_sort(family.begin(), family.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(points[a].phi) < std::abs(points[b].phi);
    });
    families.push_back(std::move(family));
  }
  return families;
}

namespace {

std::filesystem::path comparison_of(const std::filesystem::path& points_dir, const SweepPoint& p) {
  return points_dir / p.name / "comparison.h5";
}

// /points/bump_*: -1 (height, taus) and 0 (found) for a point without a finished comparison
// or one written without the /energy group.
void collect_bumps(h5::Group points_group, const SweepSpec& spec,
                   const std::filesystem::path& points_dir) {
  std::vector<std::int64_t> found;
  std::vector<double> height, onset, peak;
  double minimum_rise = -1.0;
  for (const auto& point : spec.points) {
    const auto path = comparison_of(points_dir, point);
    bool have = false;
    if (std::filesystem::exists(path)) {
      h5::InputFile input(path);
      if (input.exists("energy")) {
        const auto energy = input.open_group("energy");
        found.push_back(energy.read_integer_attribute("bump_found"));
        height.push_back(energy.read_double_attribute("bump_height"));
        onset.push_back(energy.read_double_attribute("bump_onset_tau"));
        peak.push_back(energy.read_double_attribute("bump_peak_tau"));
        minimum_rise = energy.read_double_attribute("bump_minimum_rise");
        have = true;
      }
    }
    if (!have) {
      found.push_back(0);
      height.push_back(-1.0);
      onset.push_back(-1.0);
      peak.push_back(-1.0);
    }
  }
  points_group.write("bump_found", found);
  points_group.write("bump_height", height);
  points_group.write("bump_onset_tau", onset);
  points_group.write("bump_peak_tau", peak);
  points_group.attribute("bump_minimum_rise", minimum_rise);  // -1 when no point has /energy
}

// The speed-kurtosis curves of a finished point against 1/Gamma and against tau (tau > 0).
bool read_kurtosis(const std::filesystem::path& path, Curve& against_gamma, Curve& against_tau) {
  if (!std::filesystem::exists(path)) return false;
  h5::InputFile input(path);
  if (!input.exists("kurtosis/inverse_gamma") || !input.exists("kurtosis/speed")) return false;
  const auto kurtosis = input.open_group("kurtosis");
  const auto tau = kurtosis.read_doubles("tau");
  const auto speed = kurtosis.read_doubles("speed");
  against_gamma = {kurtosis.read_doubles("inverse_gamma"), speed};
  against_tau = {tau, speed};
  return true;
}

// One row per family of /kurtosis_collapse.
struct CollapseRows {
  std::vector<double> restitution, width, packing, particles, dimension, sign, curves, spread_gamma,
      spread_tau, ratio, gamma_low, gamma_high, tau_low, tau_high;
  std::vector<std::int64_t> seed;
  std::vector<std::string> members;

  void add(const SweepPoint& p, const KurtosisCollapse& collapse, const std::string& names) {
    restitution.push_back(p.restitution);
    width.push_back(p.width);
    packing.push_back(p.packing_fraction);
    particles.push_back(double(p.particles));
    dimension.push_back(p.dimension);
    seed.push_back(std::int64_t(p.seed));
    sign.push_back(p.phi < 0.0 ? -1.0 : 1.0);
    curves.push_back(double(collapse.inverse_gamma.curves));
    spread_gamma.push_back(collapse.inverse_gamma.spread);
    spread_tau.push_back(collapse.tau.spread);
    ratio.push_back(collapse.ratio);
    gamma_low.push_back(collapse.inverse_gamma.low);
    gamma_high.push_back(collapse.inverse_gamma.high);
    tau_low.push_back(collapse.tau.low);
    tau_high.push_back(collapse.tau.high);
    members.push_back(names);
  }

  void write(h5::Group g) const {
    g.write("restitution", restitution);
    g.write("width", width);
    g.write("packing_fraction", packing);
    g.write("particles", particles);
    g.write("dimension", dimension);
    g.write("seed", seed);
    g.write("phi_sign", sign);
    g.write("curves", curves);
    g.write("spread_inverse_gamma", spread_gamma);
    g.write("spread_tau", spread_tau);
    g.write("ratio", ratio);
    g.write("inverse_gamma_low", gamma_low);
    g.write("inverse_gamma_high", gamma_high);
    g.write("tau_low", tau_low);
    g.write("tau_high", tau_high);
    g.write("points", members);
    g.attribute("definition",
                "speed kurtosis of the points of one family (same phi sign, r, width, nu, N, "
                "D, seed; different phi) on 50 logarithmic grid values of the range all cover; "
                "spread = RMS over the grid of the standard deviation across the curves, "
                "against 1/Gamma and against tau; ratio = spread_inverse_gamma / spread_tau, "
                "<< 1 when the curves collapse against 1/Gamma; -1 = undefined "
                "(comparisons/kurtosis_collapse.hpp)");
  }
};

}  // namespace

void write_sweep_observables(h5::File& file, const SweepSpec& spec,
                             const std::filesystem::path& points_dir) {
  collect_bumps(file.open_group("points"), spec, points_dir);
  CollapseRows rows;
  for (const auto& family : phi_families(spec.points)) {
    std::vector<Curve> against_gamma, against_tau;
    std::string names;
    for (std::size_t i : family) {
      Curve g, t;
      if (!read_kurtosis(comparison_of(points_dir, spec.points[i]), g, t)) continue;
      against_gamma.push_back(std::move(g));
      against_tau.push_back(std::move(t));
      names += (names.empty() ? "" : " ") + spec.points[i].name;
    }
    if (against_gamma.size() >= 2)
      rows.add(spec.points[family.front()], kurtosis_collapse(against_gamma, against_tau), names);
  }
  rows.write(file.create_group("kurtosis_collapse"));
}

}  // namespace freecool::comparisons
