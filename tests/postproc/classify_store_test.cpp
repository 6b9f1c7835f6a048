// Classifying a stored sweep (postproc/outcomes.hpp) and writing the labels into its summary
// (sweep/store_outcomes.hpp): a synthetic store written with the store's own writer, one run
// per label, checked against the labels its closed-form traces must get (docs/classify.md).
#include <gtest/gtest.h>

#include <sys/mount.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "postproc/outcomes.hpp"
#include "synthetic_store.hpp"

namespace broach::postproc {
namespace {

using testing::Behaviour;
using testing::SyntheticRun;

// One run per label. U0/c = Fr / sqrt((λ/L)/2π): at λ/L = 1.5, c corresponds to Fr 0.4886.
std::vector<SyntheticRun> one_of_each() {
  std::vector<SyntheticRun> v;
  const auto add = [&](double Fr, double heading, Behaviour b) {
    SyntheticRun r;
    r.Fr = Fr;
    r.lambda_over_L = 1.5;
    r.heading_deg = heading;
    r.b = b;
    v.push_back(r);
  };
  add(0.20, 0, {0.50, 0.70});                    // none
  add(0.30, 0, {0.80, 0.95});                    // marginal: peaks at 0.95 c
  add(0.40, 0, {1.00, 1.00, true});              // surf-riding: U0 < c, held at c
  add(0.55, 0, {1.00, 1.00, true});              // wave-blocking: U0 > c, held at c
  add(0.60, 0, {1.10, 1.10});                    // overtaking
  add(0.40, 20, {1.00, 1.00, true, 30, true});   // broach: 30°, nozzle at 23°, r and r' > 0
  add(0.45, 20, {1.00, 1.00, true, 30, false});  // marginal broach: constant yaw rate
  add(0.35, 20, {1.00, 1.00, true, 15, true});   // no broach: 15° < 20°
  add(0.50, 20, {1.00, 1.00, true, 0, false, "pending"});  // never ran
  return v;
}

TEST(ClassifyStore, SyntheticStoreGetsTheLabelsItsTracesWereBuiltFor) {
  const auto dir = testing::scratch();
  const auto out = dir / "synthetic.h5";
  testing::write_synthetic_store(out, one_of_each());
  const SweepOutcomes s = classify_store(out);
  ASSERT_EQ(s.cells.size(), 9u);
  const char* surf[] = {"none",       "marginal",    "surf-riding", "wave-blocking",
                        "overtaking", "surf-riding", "surf-riding", "surf-riding"};
  const char* broach[] = {"none", "none", "none", "none", "none", "broach", "marginal", "none"};
  for (int i = 0; i < 8; ++i) {
    SCOPED_TRACE(i);
    EXPECT_TRUE(s.cells[i].labelled) << s.cells[i].note;
    EXPECT_EQ(s.cells[i].surf, surf[i]);
    EXPECT_EQ(s.cells[i].broach, broach[i]);
  }
  EXPECT_FALSE(s.cells[8].labelled);
  EXPECT_EQ(s.cells[8].note, "pending");
  // c and U0 as stored with each run: Lpp 18.5 m, g 9.81 m/s².
  const double c = std::sqrt(9.81 * 1.5 * 18.5 / (2 * std::acos(-1.0)));
  EXPECT_NEAR(s.cells[0].celerity_mps, c, 1e-12);
  EXPECT_NEAR(s.cells[0].calm_speed_mps, 0.2 * std::sqrt(9.81 * 18.5), 1e-12);
  EXPECT_NEAR(s.cells[1].peak_speed_over_celerity, 0.95, 1e-12);
  EXPECT_NEAR(s.cells[4].mean_speed_vs_celerity_pct, 10.0, 1e-9);
  EXPECT_NEAR(s.cells[5].max_heading_dev_deg, 30.0, 1e-9);
  EXPECT_EQ(s.cells[5].broach_side, "starboard");
  EXPECT_TRUE(std::isfinite(s.cells[5].broach_time_s));
}

// A store whose runs carry no constants (written before runs stored them) is classified
// with the constants of its stored case: the same cells, bit for bit.
TEST(ClassifyStore, RunsWithoutStoredConstantsAreClassifiedWithThoseOfTheStoredCase) {
  const auto dir = testing::scratch();
  testing::write_synthetic_store(dir / "with.h5", one_of_each());
  testing::write_synthetic_store(dir / "without.h5", one_of_each(), /*with_constants=*/false);
  const SweepOutcomes a = classify_store(dir / "with.h5"), b = classify_store(dir / "without.h5");
  ASSERT_EQ(a.cells.size(), b.cells.size());
  ASSERT_FALSE(sweep::read_store(dir / "without.h5", false).summary.empty());
  for (const auto& [id, run] : sweep::read_store(dir / "without.h5", false).runs) EXPECT_FALSE(run.constants.known()) << id;
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a.cells[i].surf, b.cells[i].surf);
    EXPECT_EQ(a.cells[i].broach, b.cells[i].broach);
    EXPECT_EQ(a.cells[i].note, b.cells[i].note);
    EXPECT_TRUE(a.cells[i].celerity_mps == b.cells[i].celerity_mps ||
                (std::isnan(a.cells[i].celerity_mps) && std::isnan(b.cells[i].celerity_mps)));
    EXPECT_TRUE(a.cells[i].mean_speed_vs_calm_pct == b.cells[i].mean_speed_vs_calm_pct ||
                (std::isnan(a.cells[i].mean_speed_vs_calm_pct) && std::isnan(b.cells[i].mean_speed_vs_calm_pct)));
  }
  EXPECT_TRUE(std::isnan(a.cells[8].celerity_mps));  // pending: no run, no constants
}

TEST(ClassifyStore, LabelsWrittenToTheSummaryReadBackAndTheStoreStaysReadable) {
  const auto dir = testing::scratch();
  const auto out = dir / "synthetic.h5";
  testing::write_synthetic_store(out, one_of_each());
  const auto before = sweep::read_store(out, true);
  SweepOutcomes s = classify_store(out);
  sweep::OutcomeColumns cols = to_columns(s.cells);
  cols.classified_utc = "2024-01-01T00:00:00Z";
  cols.params_json = thresholds_json({});
  sweep::write_outcomes(out, cols);
  // Twice: the second write replaces the columns of the first.
  sweep::write_outcomes(out, cols);
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".outcomes.tmp"));

  const auto back = sweep::read_outcomes(out);
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->size(), 9u);
  EXPECT_EQ(back->surf[3], "wave-blocking");
  EXPECT_EQ(back->broach[5], "broach");
  EXPECT_EQ(back->broach_side[5], "starboard");
  EXPECT_EQ(back->surf[8], "");
  EXPECT_EQ(back->classify_message[8], "pending");
  EXPECT_TRUE(std::isnan(back->broach_time_s[0]));
  EXPECT_EQ(back->classified_utc, "2024-01-01T00:00:00Z");
  EXPECT_NE(back->params_json.find("capture_band"), std::string::npos);

  // Everything the store held is still there and reads the same.
  const auto after = sweep::read_store(out, true);
  ASSERT_EQ(after.summary.size(), before.summary.size());
  for (std::size_t i = 0; i < after.summary.size(); ++i) {
    EXPECT_EQ(after.summary[i].job_id, before.summary[i].job_id);
    EXPECT_EQ(after.summary[i].status, before.summary[i].status);
  }
  ASSERT_EQ(after.runs.size(), before.runs.size());
  for (const auto& [id, r] : before.runs) EXPECT_EQ(after.runs.at(id).trace, r.trace);
  EXPECT_EQ(after.header.case_text, before.header.case_text);

  // And maps read the stored labels instead of classifying again.
  const SweepOutcomes loaded = load_outcomes(out);
  EXPECT_TRUE(loaded.from_store);
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    EXPECT_EQ(loaded.cells[i].surf, s.cells[i].surf);
    EXPECT_EQ(loaded.cells[i].broach, s.cells[i].broach);
    EXPECT_EQ(loaded.cells[i].labelled, s.cells[i].labelled);
  }
}

TEST(ClassifyStore, AnUnclassifiedStoreIsClassifiedInMemory) {
  const auto dir = testing::scratch();
  const auto out = dir / "synthetic.h5";
  testing::write_synthetic_store(out, one_of_each());
  EXPECT_FALSE(sweep::read_outcomes(out).has_value());
  const SweepOutcomes s = load_outcomes(out);
  EXPECT_FALSE(s.from_store);
  EXPECT_EQ(s.cells[2].surf, "surf-riding");
}

TEST(ClassifyStore, OutcomesOfTheWrongLengthAreRefusedAndTheStoreIsUntouched) {
  const auto dir = testing::scratch();
  const auto out = dir / "synthetic.h5";
  testing::write_synthetic_store(out, one_of_each());
  auto cols = sweep::OutcomeColumns::unlabelled(3);
  EXPECT_THROW(sweep::write_outcomes(out, cols), sweep::StoreError);
  EXPECT_FALSE(sweep::read_outcomes(out).has_value());
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".outcomes.tmp"));
  EXPECT_EQ(sweep::read_store(out, false).summary.size(), 9u);
}

// Writing the outcomes copies the store; on a disk without room for the copy that is a
// disk-full StoreError (exit 4), refused before the copy starts, and the store is left
// whole. A real tmpfs a little larger than the store (needs root and mount(2)).
TEST(ClassifyStore, OutcomesOnAFullDiskAreADiskFullAndTheStoreIsUntouched) {
  const auto dir = testing::scratch();
  const auto made = dir / "synthetic.h5";
  testing::write_synthetic_store(made, one_of_each());
  const auto mnt = dir / "tiny";
  std::filesystem::create_directories(mnt);
  const auto size_k = std::filesystem::file_size(made) / 1024 + 64;
  const std::string opts = "size=" + std::to_string(size_k) + "k";
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, opts.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  struct Unmount {
    std::filesystem::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const auto out = mnt / "synthetic.h5";
  std::filesystem::copy_file(made, out);
  const sweep::OutcomeColumns cols = to_columns(classify_store(out).cells);
  try {
    sweep::write_outcomes(out, cols);
    FAIL() << "no error";
  } catch (const sweep::StoreError& e) {
    EXPECT_TRUE(e.disk_full()) << e.what();
    EXPECT_NE(std::string(e.what()).find("unchanged"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".outcomes.tmp"));
  EXPECT_FALSE(sweep::read_outcomes(out).has_value());
  EXPECT_EQ(sweep::read_store(out, false).summary.size(), 9u);
}

}  // namespace
}  // namespace broach::postproc
