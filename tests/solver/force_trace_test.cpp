// Each force model's wrench in the trace (RunSettings::forces): the columns are the whole
// right-hand side of the equations of motion, so with the trace's own accelerations they
// close (M_RB + A) ν̇ = ramp · Σ columns; they equal total_wrench's terms recomputed at a
// recorded state; names are unique; and recording them changes no other channel by a bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>

#include "knrm_craft.hpp"
#include "solver/simulation.hpp"
#include "solver/trace_csv.hpp"

namespace broach {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A short stern-quartering run (Fr 0.4, H/λ 0.06, λ/L 1.2, 20°) on the coarse 30-panel mesh:
// the wave, the autopilot and every force model at work within a few seconds.
struct ShortRun {
  const BuiltCraft& built;
  RunConditions cond;
  RunSettings settings;
  explicit ShortRun(const BuiltCraft& b = testing::knrm_craft(30)) : built(b) {
    cond = free_sailing_conditions(built.craft, testing::calm_state(built, 0.4), 0.06, 1.2,
                                   20.0 * kPi / 180.0);
    settings.duration_s = 6.0;
  }
  RunResult run(bool forces) const {
    RunSettings s = settings;
    s.forces = forces;
    return simulate(built.craft, cond, s);
  }
};

Vector6d row_sum(const Trace& tr, std::size_t row) {
  Vector6d sum = Vector6d::Zero();
  for (std::size_t k = 0; k < tr.force_channels.size(); ++k) sum(k % 6) += tr.force(row, k);
  return sum;
}

TEST(ForceTrace, ColumnsCloseTheEquationsOfMotionWithTheRecordedAccelerations) {
  // (M_RB + A) ν̇ = ramp (Σ_models τ_i + weight − C_RB(ν) ν), docs/solver.md: the columns are
  // every term of the right-hand side, the trace has ν̇ (du ... dr), so the balance must
  // close to round-off at every row, during the ramp too.
  const ShortRun s;
  const RunResult r = s.run(true);
  ASSERT_EQ(r.status, RunStatus::completed) << r.message;
  const Craft& craft = s.built.craft;
  ASSERT_EQ(r.trace.force_channels.size(), 6 * (craft.forces.size() + 2));
  ASSERT_EQ(r.trace.forces.size(), r.trace.rows.size() * r.trace.force_channels.size());
  const Matrix6d M = craft.body.total_mass();
  const double weight = craft.body.mass_kg * craft.g_m_s2;
  const double t_ramp = s.settings.ramp_steps * r.dt_s;
  for (std::size_t i = 0; i < r.trace.rows.size(); ++i) {
    Vector6d acc;
    for (int k = 0; k < 6; ++k) acc(k) = r.trace.rows[i][static_cast<int>(Channel::du) + k];
    const double ramp = ramp_factor(r.trace(i, Channel::t), t_ramp);
    const Vector6d lhs = M * acc;
    const Vector6d rhs = ramp * row_sum(r.trace, i);
    for (int k = 0; k < 6; ++k)
      ASSERT_NEAR(lhs(k), rhs(k), 1e-9 * weight * (k < 3 ? 1.0 : craft.Lpp_m))
          << "row " << i << " component " << k;
  }
}

TEST(ForceTrace, ColumnsEqualTotalWrenchTermsRecomputedAtRecordedStates) {
  // With the constant radiation model no force model has memory, so total_wrench can be
  // evaluated again at any recorded row: rebuild its state, controls and ramped wave, ask
  // for per_model; the columns are its terms, and models + gravity its total. Rows: t = 0
  // (no wave yet), one inside the ramp, one in full waves with the autopilot at work. (The
  // default convolution model depends on the velocity history, which a single recorded
  // row does not hold; the test above closes the equations with it.)
  const BuiltCraft memoryless =
      build_craft_model(testing::knrm_case_constant_radiation(), "bare", testing::cached(30));
  const ShortRun s(memoryless);
  const RunResult r = s.run(true);
  const Craft& craft = s.built.craft;
  const Trace& tr = r.trace;
  const double t_ramp = s.settings.ramp_steps * r.dt_s;
  const double scale = craft.body.mass_kg * craft.g_m_s2;
  for (const std::size_t i : {std::size_t{0}, std::size_t{10}, tr.rows.size() - 1}) {
    const double t = tr(i, Channel::t);
    MotionState st;
    st.position_e = {tr(i, Channel::x_e), tr(i, Channel::y_e), tr(i, Channel::z_e)};
    st.euler_rad = {tr(i, Channel::roll), tr(i, Channel::pitch), tr(i, Channel::yaw)};
    st.velocity_b = {tr(i, Channel::u), tr(i, Channel::v), tr(i, Channel::w)};
    st.omega_b = {tr(i, Channel::p), tr(i, Channel::q), tr(i, Channel::r)};
    const Controls u{s.cond.jet_setting, tr(i, Channel::nozzle)};
    RegularWave wave{s.cond.wave_height_m, s.cond.wave_length_m, craft.g_m_s2, craft.rho_kg_m3,
                     1.0};
    wave.amplitude_scale = ramp_factor(t, t_ramp);
    RunWorkspace ws(craft);
    std::vector<Wrench> per;
    const Wrench total = total_wrench(craft, ws, t, st, u, &wave, s.cond.speed_mps, &per);
    ASSERT_EQ(per.size(), craft.forces.size());
    Vector6d models_and_gravity = Vector6d::Zero();
    for (std::size_t m = 0; m < per.size() + 1; ++m)
      for (int k = 0; k < 6; ++k) {
        const double column = tr.force(i, 6 * m + static_cast<std::size_t>(k));
        if (m < per.size()) {
          EXPECT_NEAR(column, per[m].vector()(k), 1e-12 * scale) << "row " << i << " model " << m;
        }
        models_and_gravity(k) += column;
      }
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(models_and_gravity(k), total.vector()(k), 1e-9 * scale) << "row " << i;
    // The Coriolis columns are −C_RB(ν) ν at that state.
    const Vector6d c = -craft.body.coriolis(st.nu());
    for (int k = 0; k < 6; ++k)
      EXPECT_DOUBLE_EQ(tr.force(i, 6 * (per.size() + 1) + static_cast<std::size_t>(k)), c(k));
  }
}

TEST(ForceTrace, RecordingForcesLeavesEveryChannelBitwiseIdentical) {
  // The columns are the k1 evaluation the integrator made anyway: with or without them the
  // run is the same bit for bit, and without them the trace has no force data at all.
  const ShortRun s;
  const RunResult with = s.run(true);
  const RunResult without = s.run(false);
  ASSERT_EQ(with.trace.rows.size(), without.trace.rows.size());
  EXPECT_EQ(0, std::memcmp(with.trace.rows.data(), without.trace.rows.data(),
                           with.trace.rows.size() * sizeof(with.trace.rows[0])));
  EXPECT_EQ(with.steps, without.steps);
  EXPECT_TRUE(without.trace.force_channels.empty());
  EXPECT_TRUE(without.trace.forces.empty());
  // And twice with forces: the force columns themselves are reproducible bit for bit.
  const RunResult again = s.run(true);
  ASSERT_EQ(again.trace.forces.size(), with.trace.forces.size());
  EXPECT_EQ(0, std::memcmp(again.trace.forces.data(), with.trace.forces.data(),
                           with.trace.forces.size() * sizeof(double)));
}

TEST(ForceTrace, CsvEndsWithTheForceColumnsAndIsUnchangedWithoutThem) {
  // The CSV of a run with forces is the CSV without them plus one column per wrench
  // component at the end of every line, named <model>_X_N ... <model>_N_Nm.
  const ShortRun s;
  const RunResult with = s.run(true);
  const RunResult without = s.run(false);
  std::ostringstream a, b;
  write_trace_csv(a, with.trace, s.cond.heading_rad);
  write_trace_csv(b, without.trace, s.cond.heading_rad);
  std::istringstream la(a.str()), lb(b.str());
  std::string x, y;
  std::size_t lines = 0;
  while (std::getline(lb, y)) {
    ASSERT_TRUE(std::getline(la, x));
    ASSERT_EQ(x.rfind(y + ",", 0), 0u) << "line " << lines;
    const std::string extra = x.substr(y.size() + 1);
    EXPECT_EQ(static_cast<std::size_t>(std::count(extra.begin(), extra.end(), ',')) + 1,
              with.trace.force_channels.size());
    if (lines == 0) {
      EXPECT_EQ(extra.rfind("froude_krylov_hydrostatic_X_N,froude_krylov_hydrostatic_Y_N,", 0), 0u)
          << extra;
      EXPECT_NE(extra.find("waterjet_N_Nm"), std::string::npos) << extra;
      EXPECT_NE(extra.find("gravity_Z_N"), std::string::npos) << extra;
      EXPECT_EQ(extra.substr(extra.size() - 13), "coriolis_N_Nm") << extra;
    }
    ++lines;
  }
  EXPECT_FALSE(std::getline(la, x));
  EXPECT_EQ(lines, without.trace.rows.size() + 1);
}

// A model for the naming rule only: two models of one craft may share a name.
class NamedModel : public ForceModel {
 public:
  explicit NamedModel(std::string n) : n_(std::move(n)) {}
  std::string_view name() const override { return n_; }
  Wrench evaluate(const ForceInput&, ForceWorkspace*) const override { return {}; }

 private:
  std::string n_;
};

TEST(ForceTrace, ChannelNamesAreUniqueWithUnitsAndInCraftOrder) {
  const Craft& knrm = testing::knrm_craft(30).craft;
  const std::vector<ForceChannel> ch = force_channels(knrm);
  std::set<std::string> names;
  for (const auto& c : ch) EXPECT_TRUE(names.insert(c.name).second) << c.name;
  ASSERT_EQ(ch.size(), 6 * (knrm.forces.size() + 2));
  for (std::size_t m = 0; m < knrm.forces.size(); ++m) {
    EXPECT_EQ(ch[6 * m].name, std::string(knrm.forces[m]->name()) + "_X");
    EXPECT_EQ(ch[6 * m].unit, "N");
    EXPECT_EQ(ch[6 * m + 5].name, std::string(knrm.forces[m]->name()) + "_N");
    EXPECT_EQ(ch[6 * m + 5].unit, "N m");
  }
  EXPECT_EQ(ch[ch.size() - 12].name, "gravity_X");
  EXPECT_EQ(ch.back().name, "coriolis_N");
  // A repeated model name gets _2 on its second use.
  const Craft twin{.forces = {std::make_shared<NamedModel>("jet"), std::make_shared<NamedModel>("jet")}};
  const std::vector<ForceChannel> t = force_channels(twin);
  ASSERT_EQ(t.size(), 24u);
  EXPECT_EQ(t[0].name, "jet_X");
  EXPECT_EQ(t[6].name, "jet_2_X");
  EXPECT_EQ(t[12].name, "gravity_X");
}

}  // namespace
}  // namespace broach
