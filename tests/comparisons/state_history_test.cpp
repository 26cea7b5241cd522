// The persistence rule and the state history (comparisons/state_history.hpp) on constructed
// series on the analysis clock (tau = 0, then a fixed number of samples per decade): a
// flicker does not count, a transient cluster phase HC -> CL -> HC does, a state that begins
// too near the end of a run is not counted, and the state at each T_g line is the persistent
// state of the first sample below it, with T_g(tau) = (1 + tau)^-2 (Haff's law) so that the
// crossing times are known in closed form.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "comparisons/state_history.hpp"

namespace fc = freecool::comparisons;
using S = fc::CoolingState;

namespace {

// tau = 0, then 10^(k/per_decade) for k = -per_decade .. (the first at tau = 0.1).
std::vector<double> log_clock(int per_decade, std::size_t samples) {
  std::vector<double> tau = {0.0};
  for (std::size_t k = 0; tau.size() < samples; ++k)
    tau.push_back(std::pow(10.0, -1.0 + double(k) / per_decade));
  return tau;
}

// `base` everywhere but `state` at the samples [first, last].
std::vector<S> with_run(std::size_t samples, S base, S state, std::size_t first, std::size_t last) {
  std::vector<S> states(samples, base);
  for (std::size_t i = first; i <= last; ++i) states[i] = state;
  return states;
}

std::vector<std::string> labels(const fc::StateHistory& history) {
  std::vector<std::string> result;
  for (const auto& state : history.persistent) result.push_back(fc::persistent_label(state));
  return result;
}

}  // namespace

TEST(StateHistory, SingleSampleFlickerNeverCounts) {
  const auto tau = log_clock(5, 21);  // tau = 0, 0.1 .. 631
  for (S flicker : {S::strong_shear, S::clustering, S::shear_bands}) {
    const auto history = fc::state_history(tau, with_run(21, S::homogeneous, flicker, 9, 9));
    EXPECT_EQ(history.sequence_text(), "HC") << fc::state_label(flicker);
    EXPECT_EQ(history.final_state, S::homogeneous);
    EXPECT_FALSE(history.transient());
    for (const auto& state : history.persistent) EXPECT_EQ(state, S::homogeneous);
  }
  // Any positive persistence rejects a single sample, however coarse the clock.
  const auto coarse = log_clock(1, 6);
  EXPECT_EQ(fc::state_history(coarse, with_run(6, S::homogeneous, S::clustering, 3, 3), 0.01)
                .sequence_text(),
            "HC");
}

TEST(StateHistory, TwoSamplesCountOnlyWhenTheySpanTheFraction) {
  // 5 per decade: two samples span 0.2 decade < 0.25, not a persistent state; three do.
  const auto fine = log_clock(5, 21);
  EXPECT_EQ(fc::state_history(fine, with_run(21, S::homogeneous, S::strong_shear, 8, 9))
                .sequence_text(),
            "HC");
  EXPECT_EQ(fc::state_history(fine, with_run(21, S::homogeneous, S::strong_shear, 8, 10))
                .sequence_text(),
            "HC>SS>HC");
  // 4 per decade (the paper sweep's clock): two samples span exactly 0.25 decade, and count,
  // although log10 of tau rounded to 9 digits may come out a hair short of 0.25.
  auto quarter = log_clock(4, 17);
  for (auto& t : quarter) t = std::stod(fmt::format("{:.9g}", t));
  EXPECT_EQ(fc::state_history(quarter, with_run(17, S::homogeneous, S::strong_shear, 8, 9))
                .sequence_text(),
            "HC>SS>HC");
}

TEST(StateHistory, TransientClusterPhaseCountsAndIsDatedBack) {
  const auto tau = log_clock(5, 21);
  const auto history = fc::state_history(tau, with_run(21, S::homogeneous, S::clustering, 10, 13));
  EXPECT_EQ(history.sequence_text(), "HC>CL>HC");
  EXPECT_EQ(history.final_state, S::homogeneous);
  EXPECT_TRUE(history.transient());
  ASSERT_EQ(history.sequence_tau.size(), 3u);
  EXPECT_EQ(history.sequence_tau[0], 0.0);
  EXPECT_EQ(history.sequence_tau[1], tau[10]);  // from the first clustered sample on
  EXPECT_EQ(history.sequence_tau[2], tau[14]);
  for (std::size_t i = 0; i < tau.size(); ++i)
    EXPECT_EQ(history.persistent[i], i >= 10 && i <= 13 ? S::clustering : S::homogeneous) << i;
}

TEST(StateHistory, FullSequenceWithShearClustersAndDissolution) {
  const auto tau = log_clock(5, 26);
  std::vector<S> states(26, S::homogeneous);
  for (std::size_t i = 6; i <= 9; ++i) states[i] = S::strong_shear;
  states[11] = S::homogeneous;  // a flicker inside the clustered phase: splits it, not undone
  for (std::size_t i = 10; i <= 18; ++i)
    if (i != 11) states[i] = S::clustering;
  const auto history = fc::state_history(tau, states);
  EXPECT_EQ(history.sequence_text(), "HC>SS>CL>HC");
  EXPECT_TRUE(history.transient());
  EXPECT_EQ(history.persistent[11], S::strong_shear);  // CL at 10 alone did not persist yet
  EXPECT_EQ(history.persistent[12], S::clustering);
  // Developing without a way back is no transient.
  const auto developing = fc::state_history(std::vector<double>(tau.begin(), tau.begin() + 19),
                                            std::vector<S>(states.begin(), states.begin() + 19));
  EXPECT_EQ(developing.sequence_text(), "HC>SS>CL");
  EXPECT_FALSE(developing.transient());
}

TEST(StateHistory, StateBeginningTooNearTheEndIsNotCounted) {
  const auto tau = log_clock(5, 21);
  const auto history = fc::state_history(tau, with_run(21, S::homogeneous, S::clustering, 19, 20));
  EXPECT_EQ(history.sequence_text(), "HC");
  EXPECT_EQ(history.final_state, S::homogeneous);
  EXPECT_EQ(history.persistent.back(), S::homogeneous);
  // A run too short for any state to persist has none.
  const auto short_run = fc::state_history({0.0, 0.1}, {S::homogeneous, S::homogeneous});
  EXPECT_EQ(short_run.sequence_text(), "none");
  EXPECT_FALSE(short_run.final_state.has_value());
  EXPECT_EQ(labels(short_run), (std::vector<std::string>{"none", "none"}));
  EXPECT_EQ(fc::state_history({}, {}).sequence_text(), "none");
}

TEST(StateHistory, SamplesBeforeTheFirstPersistentStateHaveNone) {
  // Aggregation at once: tau = 0 is homogeneous (it spans nothing), clusters from the first
  // sample on.
  const auto tau = log_clock(5, 11);
  const auto history = fc::state_history(tau, with_run(11, S::clustering, S::homogeneous, 0, 0));
  EXPECT_EQ(history.sequence_text(), "CL");
  EXPECT_FALSE(history.persistent[0].has_value());
  EXPECT_EQ(history.persistent[1], S::clustering);
}

TEST(StateHistory, ZeroPersistenceKeepsEveryRun) {
  const auto tau = log_clock(5, 6);
  const std::vector<S> states = {S::homogeneous, S::strong_shear, S::strong_shear,
                                 S::clustering,  S::homogeneous,  S::homogeneous};
  EXPECT_EQ(fc::state_history(tau, states, 0.0).sequence_text(), "HC>SS>CL>HC");
}

TEST(StateHistory, BadInputIsRefused) {
  EXPECT_THROW(fc::state_history({0.0, 1.0}, {S::homogeneous}), std::invalid_argument);
  EXPECT_THROW(fc::state_history({0.0}, {S::homogeneous}, -0.1), std::invalid_argument);
  EXPECT_THROW(fc::state_history({1.0, 0.5}, {S::homogeneous, S::homogeneous}),
               std::invalid_argument);
}

TEST(StateHistory, StateAtEachTemperatureLineUnderHaffCooling) {
  const auto tau = log_clock(5, 17);  // to tau = 100: T_g = (1 + tau)^-2 down to 9.8e-5
  std::vector<double> temperature;
  for (double t : tau) temperature.push_back(1.0 / ((1.0 + t) * (1.0 + t)));
  // Clusters from tau = 10^0.4 = 2.5 to 10^1.2 = 15.8, HC before and after.
  const auto history = fc::state_history(tau, with_run(17, S::homogeneous, S::clustering, 8, 12));
  ASSERT_EQ(history.sequence_text(), "HC>CL>HC");
  const auto crossings = fc::states_at_temperatures(tau, temperature, history, {0.5, 1e-2, 1e-4, 1e-5});
  ASSERT_EQ(crossings.size(), 4u);
  // T_g < 0.5 from tau > sqrt(2) - 1 = 0.414: the first such sample is 10^-0.2 = 0.63 (HC).
  EXPECT_DOUBLE_EQ(crossings[0].tau, std::pow(10.0, -0.2));
  EXPECT_EQ(crossings[0].state, S::homogeneous);
  // T_g < 1e-2 from tau > 9: the first sample is tau = 10, inside the clustered phase.
  EXPECT_DOUBLE_EQ(crossings[1].tau, 10.0);
  EXPECT_EQ(crossings[1].state, S::clustering);
  // T_g < 1e-4 from tau > 99: tau = 100, homogeneous again.
  EXPECT_DOUBLE_EQ(crossings[2].tau, 100.0);
  EXPECT_EQ(crossings[2].state, S::homogeneous);
  // T_g = 1e-5 is not reached by tau = 100.
  EXPECT_EQ(crossings[3].tau, -1.0);
  EXPECT_FALSE(crossings[3].state.has_value());
  EXPECT_EQ(crossings[3].temperature, 1e-5);
}
