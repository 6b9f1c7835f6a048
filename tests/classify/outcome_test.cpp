// Metrics of Figures 13–16 against hand-computed values, wave encounters, the summary at the
// edge (names and degrees), and invalid traces or parameters reported all at once.
#include "classify/outcome.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_traces.hpp"

namespace broach::classify {
namespace {
using testing::base_params;
using testing::constant;
using testing::speed_only;

constexpr double kDeg = kPi / 180.0;

TEST(Metrics, MeanSpeedOverSettledPartAndItsPercentagesFromCelerityAndCalmSpeed) {
  // u = 4 + 0.01 t on t = 0..100 s: over the settled part [70, 100] the trapezoidal mean of
  // a linear signal is its midpoint value, ū = 4 + 0.01·85 = 4.85 m/s.
  // Figure 13: 100 (4.85 − 5)/5 = −3 %.  Figure 14 with U0 = 4: 100 (4.85 − 4)/4 = 21.25 %.
  ClassifyParams p = base_params();
  p.calm_speed_mps = 4.0;
  const Outcome o =
      classify_trace(speed_only(100.0, 1.0, [](double t) { return 4 + 0.01 * t; }), p);
  EXPECT_NEAR(o.metrics.mean_speed_mps, 4.85, 1e-12);
  EXPECT_NEAR(o.metrics.mean_speed_vs_celerity_pct, -3.0, 1e-9);
  EXPECT_NEAR(o.metrics.mean_speed_vs_calm_pct, 21.25, 1e-9);
}

TEST(Metrics, MaximumHeadingDeviationIsTheLargestMagnitudeWithItsSignAndTime) {
  // ψ_dev = 30° sin(2π t / 10) − 5°: largest magnitude −35° at t = 7.5 s (to port).
  const double set = base_params().heading_setpoint_rad;
  const Trace tr = testing::sample(
      10.0, 0.5, constant(5.0),
      [=](double t) { return set + (30.0 * std::sin(2 * kPi * t / 10) - 5.0) * kDeg; },
      constant(0.0), constant(0.0));
  const Outcome o = classify_trace(tr, base_params());
  EXPECT_NEAR(o.metrics.max_abs_heading_dev_rad, 35.0 * kDeg, 1e-12);
  EXPECT_NEAR(o.metrics.max_heading_dev_rad, -35.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(o.metrics.max_heading_dev_time_s, 7.5);
  EXPECT_NEAR(summarize(o).max_heading_dev_deg, 35.0, 1e-9);
}

TEST(WaveEncounters, CountedFromXiWrapping) {
  // ξ/λ = 0.5 − 0.1 t (stored wrapped) over 28 s ends at −2.3: the crests at 0, −1, −2 passed G.
  Trace tr = speed_only(28.0, 0.5, constant(4.0));
  for (double t : tr.t_s) {
    const double x = 0.5 - 0.1 * t;
    tr.xi_over_lambda.push_back(x - std::floor(x));
  }
  const auto [n, from] = wave_encounters(tr, base_params());
  ASSERT_TRUE(n);
  EXPECT_EQ(*n, 3);
  EXPECT_EQ(*from, EncounterSource::xi_over_lambda);
}

TEST(WaveEncounters, JitterAboutACrestCountsNothing) {
  // ξ/λ oscillating ±0.01 about a crest wraps 0.99 ↔ 0.01 many times: no crest passed G.
  Trace tr = speed_only(20.0, 0.1, constant(5.0));
  for (double t : tr.t_s) {
    const double x = 0.01 * std::sin(3 * t);
    tr.xi_over_lambda.push_back(x - std::floor(x));
  }
  EXPECT_EQ(*wave_encounters(tr, base_params()).first, 0);
}

TEST(WaveEncounters, CountedFromSpeedWhenXiIsAbsent) {
  // c − u = 5 − 4 = 1 m/s with λ = 10 m: a crest every 10 s; 35 s → 3.5 wavelengths → 3.
  ClassifyParams p = base_params();
  p.wavelength_m = 10.0;
  const Trace tr = speed_only(35.0, 0.5, constant(4.0));
  const auto [n, from] = wave_encounters(tr, p);
  ASSERT_TRUE(n);
  EXPECT_EQ(*n, 3);
  EXPECT_EQ(*from, EncounterSource::speed);
  // A craft overtaking the waves at u − c = 1 m/s passes as many crests.
  EXPECT_EQ(*wave_encounters(speed_only(35.0, 0.5, constant(6.0)), p).first, 3);
  // Without ξ/λ and without λ there is nothing to count with.
  p.wavelength_m.reset();
  EXPECT_FALSE(wave_encounters(tr, p).first);
}

TEST(Outcome, SummaryCarriesNamesDegreesAndStatus) {
  // A craft captured at c that broaches to port at t = 6.4 s (ψ_dev = −0.5 t² deg, δ = −δmax).
  const double set = base_params().heading_setpoint_rad;
  Trace tr = testing::sample(
      10.0, 0.1, constant(5.0), [=](double t) { return set - 0.5 * t * t * kDeg; },
      [](double t) { return -t * kDeg; }, constant(-23.0 * kDeg));
  tr.status = "capsized";
  const Outcome o = classify_trace(tr, base_params());
  const OutcomeSummary s = summarize(o);
  EXPECT_EQ(s.surf, "surf-riding");
  EXPECT_EQ(s.broach, "broach");
  ASSERT_TRUE(s.broach_side);
  EXPECT_EQ(*s.broach_side, "port");
  ASSERT_TRUE(s.broach_time_s);
  EXPECT_NEAR(*s.broach_time_s, 6.4, 1e-9);
  EXPECT_NEAR(s.max_heading_dev_deg, 50.0, 1e-9);
  EXPECT_NEAR(s.mean_speed_vs_celerity_pct, 0.0, 1e-9);
  EXPECT_NEAR(s.mean_speed_vs_calm_pct, 100.0 * (5.0 - 4.5) / 4.5, 1e-9);
  EXPECT_EQ(s.status, "capsized");
  EXPECT_FALSE(s.xi_over_lambda);  // no ξ/λ in this trace
}

TEST(Outcome, EveryInvalidParameterIsReportedAtOnce) {
  // c and U0 are required (> 0); δmax must be positive; 0.9 must lie in (0, 1).
  ClassifyParams p;
  p.nozzle_max_rad = -1.0;
  p.marginal_surf_fraction = 1.5;
  try {
    classify_trace(speed_only(10.0, 1.0, constant(4.0)), p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    std::vector<std::string> where;
    for (const auto& i : e.issues()) where.push_back(i.where);
    EXPECT_EQ(where, (std::vector<std::string>{"celerity_mps", "calm_speed_mps", "nozzle_max_rad",
                                               "marginal_surf_fraction"}));
  }
}

TEST(Outcome, InvalidTraceIsRejectedWithEveryProblem) {
  // A column of the wrong length is reported; so are time going backwards and a NaN.
  Trace tr = speed_only(4.0, 1.0, constant(4.0));
  tr.nozzle_rad.pop_back();
  EXPECT_THROW(classify_trace(tr, base_params()), InputError);
  Trace back = speed_only(4.0, 1.0, constant(4.0));
  back.t_s[3] = 1.5;
  back.u_wave_mps[1] = NAN;
  try {
    classify_trace(back, base_params());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u);
    EXPECT_EQ(e.issues()[0].where, "trace sample 1");
    EXPECT_EQ(e.issues()[1].where, "trace sample 3");
  }
}

TEST(Angles, HeadingDeviationWrapsToTheHalfOpenInterval) {
  // docs/solver.md: ψ_dev wrapped to (−180°, 180°].
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-400 * kDeg), -40 * kDeg, 1e-12);
}

}  // namespace
}  // namespace broach::classify
