// broach sweep and broach merge as a user runs them: exit codes, messages, nothing written
// for bad input, SIGKILL at random moments then --resume, SIGTERM, the lock, dry run.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "sweep_test_util.hpp"

namespace broach::sweep::test {
namespace {

using namespace std::chrono_literals;

/// 36 jobs of 100 s on a 16-panel mesh: about a second on 2 cores, long enough to be
/// killed in the middle of its runs and commits.
std::string kill_spec() {
  return std::string(R"({"description": "crash test", "case": ")") + kCase + R"(",
    "grid": {"Fr": [0.3, 0.4, 0.5], "H_over_lambda": [0.06, 0.09], "lambda_over_L": [1.0, 1.5, 2.0],
             "heading_deg": [0, 20]},
    "run": {"duration_s": 100, "panels_along": 16}})";
}

bool only_spec_files_in(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d)) {
    const auto name = e.path().filename().string();
    if (name != "spec.json" && name != "stdout.txt" && name != "stderr.txt" && name != "case.json") return false;
  }
  return true;
}

TEST(SweepCli, EveryBadSpecExitsWithCode2NamesTheKeyAndWritesNothing) {
  const auto d = scratch();
  const std::string c = std::string(R"({"case": ")") + kCase + R"(", "grid": {)";
  const std::vector<std::pair<std::string, std::string>> bad{
      {tiny_spec(", \"duraton_s\": 5"), "/run/duraton_s: unknown key"},
      {c + R"("Fr": [], "H_over_lambda": [0.06], "lambda_over_L": [1], "heading_deg": [0]}})", "/grid/Fr: empty axis"},
      {c + R"("Fr": {"from": 0.2, "to": 0.4, "step": 0}, "H_over_lambda": [0.06], "lambda_over_L": [1],
          "heading_deg": [0]}})", "/grid/Fr/step: step 0 must be > 0"},
      {c + R"("Fr": [0.3], "H_over_lambda": [0.2], "lambda_over_L": [1], "heading_deg": [0]}})",
       "/grid/H_over_lambda/0: value 0.2 out of range"},
      {c + R"("Fr": [0], "H_over_lambda": [0.06], "lambda_over_L": [1], "heading_deg": [0]}})",
       "/grid/Fr/0: value 0 out of range"},
      {R"({"case": "missing.json", "grid": {"Fr": [0.3], "H_over_lambda": [0.06], "lambda_over_L": [1],
          "heading_deg": [0]}})", "/case: case file not found"},
      {std::string(R"({"variants": ["hydrofoil"], )") + tiny_spec().substr(1), "/variants/0"},
      {"{\"case\": 3,", "malformed JSON"},
  };
  for (const auto& [text, expected] : bad) {
    SCOPED_TRACE(expected);
    write_text(d / "spec.json", text);
    const auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "out.h5").string()}, d);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("broach: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_TRUE(only_spec_files_in(d)) << "something was written";
  }
  // A bad option is an error too, before anything is written.
  write_text(d / "spec.json", tiny_spec());
  auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "out.h5").string(), "--shard", "3/2"}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  r = run_broach({"sweep", (d / "spec.json").string()}, d);  // no output anywhere
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(only_spec_files_in(d));
}

TEST(SweepCli, SigkillAtRandomMomentsThenResumeEndsAsAnUninterruptedSweep) {
  const auto d = scratch();
  write_text(d / "spec.json", kill_spec());
  const auto t0 = std::chrono::steady_clock::now();
  const auto clean = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "clean.h5").string(), "-j2"}, d);
  ASSERT_EQ(clean.code, 0) << clean.err;
  // Kill moments are fractions of the uninterrupted sweep's own wall time, so that they
  // land mid-sweep on a fast machine and a loaded one alike.
  const double clean_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  const fs::path out = d / "killed.h5";
  std::mt19937 rng(20240611);  // fixed seed: the same "random" moments every time
  std::uniform_int_distribution<int> delay_ms(std::max(20, static_cast<int>(0.03 * clean_ms)),
                                              std::max(40, static_cast<int>(0.35 * clean_ms)));
  std::set<std::string> finished_before;
  int kills = 0;
  for (int round = 0; round < 8; ++round) {
    std::vector<std::string> args{"sweep", (d / "spec.json").string(), "-o", out.string(), "-j2"};
    if (round > 0) args.push_back("--resume");
    const pid_t pid = spawn(args, d / "stdout.txt", d / "stderr.txt");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    const bool killed = ::kill(pid, SIGKILL) == 0;
    const int code = wait_for(pid);
    if (killed && code == 128 + SIGKILL) ++kills;
    SCOPED_TRACE("round " + std::to_string(round) + ", exit " + std::to_string(code));
    if (code == 0) break;  // finished before the kill
    // After every kill: OUT.h5 (if the sweep got as far as creating it) opens, and every
    // run it lists reads back whole; nothing finished before is lost.
    if (fs::exists(out)) {
      EXPECT_NO_THROW(read_store(out, true)) << "unreadable after a kill";
    }
    std::set<std::string> finished;
    for (const auto& [id, loc] : discover_runs(out)) finished.insert(id);
    for (const auto& id : finished_before) EXPECT_TRUE(finished.count(id)) << "run " << id << " lost";
    finished_before = finished;
  }
  EXPECT_GE(kills, 4) << "too few kills landed in the middle of a sweep";
  const auto last = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "-j2", "--resume"}, d);
  ASSERT_EQ(last.code, 0) << last.err;
  const auto c = read_store(out, true);
  EXPECT_EQ(c.header.state, "complete");
  EXPECT_EQ(c.summary.size(), 36u);
  std::set<std::string> ids;
  for (const auto& row : c.summary) {
    EXPECT_TRUE(ids.insert(row.job_id).second) << "duplicated " << row.job_id;
    EXPECT_TRUE(row.status.has_value()) << "missing " << row.job_id;
  }
  EXPECT_EQ(c.runs.size(), 36u);
  expect_same_results(d / "clean.h5", out);
  EXPECT_FALSE(fs::exists(out.string() + ".parts"));
}

TEST(SweepCli, ASecondSweepOnTheSameOutputIsRefusedAndSigtermStopsCleanly) {
  const auto d = scratch();
  // Long enough to still be running when the second one starts.
  write_text(d / "spec.json", std::string(R"({"case": ")") + kCase + R"(",
    "grid": {"Fr": {"from": 0.2, "to": 0.6, "step": 0.05}, "H_over_lambda": [0.06], "lambda_over_L": [1.0, 1.5, 2.0],
             "heading_deg": [0, 20]}, "run": {"duration_s": 100, "panels_along": 24}})");
  const fs::path out = d / "busy.h5";
  const pid_t first = spawn({"sweep", (d / "spec.json").string(), "-o", out.string(), "-j1"}, d / "first.out",
                            d / "first.err");
  for (int i = 0; i < 200 && !fs::exists(out); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(fs::exists(out));
  const auto second = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "--resume"}, d);
  EXPECT_EQ(second.code, 3) << second.err;
  EXPECT_NE(second.err.find("another sweep (pid " + std::to_string(first) + ")"), std::string::npos) << second.err;
  // SIGTERM: the first one finishes its run in flight, compacts and exits 128 + 15.
  ::kill(first, SIGTERM);
  EXPECT_EQ(wait_for(first), 128 + SIGTERM) << read_text(d / "first.err");
  EXPECT_NE(read_text(d / "first.err").find("--resume"), std::string::npos);
  const auto c = read_store(out, false);
  EXPECT_EQ(c.header.state, "incomplete");
  EXPECT_FALSE(fs::exists(out.string() + ".parts"));
  EXPECT_FALSE(fs::exists(out.string() + ".lock"));
  // Without --resume the existing output is refused; with it, the sweep completes.
  auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string()}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos);
  r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "--resume", "-j2"}, d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_store(out, false).header.state, "complete");
}

// An output folder broach cannot write (here a file stands where the folder should be) is
// bad input, exit 2 naming the lock file and the folder, not "another sweep holds it"
// (exit 3, which stays for a lock another process holds).
// --refine bisects the Fr intervals whose labels differ: the refined store holds the grid,
// then the refinement runs, each an ordinary job of the sweep; a later resume without
// --refine keeps them; refinement refuses shards and bad tolerances (exit 2, nothing written).
TEST(SweepCli, RefineAddsRunsWhereLabelsChangeAndAResumeWithoutItKeepsThem) {
  const auto d = scratch();
  write_text(d / "spec.json", std::string(R"({"case": ")") + kCase + R"(",
    "grid": {"Fr": [0.3, 0.35, 0.4, 0.45, 0.5], "H_over_lambda": [0.06], "lambda_over_L": [1.5], "heading_deg": [20]},
    "run": {"duration_s": 30}})");
  const fs::path out = d / "r.h5";
  auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "-j2", "--refine", "Fr=0.025"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("refinement round 1"), std::string::npos) << r.err;
  auto c = read_store(out, true);
  EXPECT_EQ(c.header.state, "complete");
  ASSERT_GT(c.summary.size(), 5u) << "the heading-20 line changes label (the test's premise)";
  std::set<double> grid = {0.3, 0.35, 0.4, 0.45, 0.5};
  for (std::size_t i = 0; i < c.summary.size(); ++i) {
    EXPECT_EQ(grid.count(c.summary[i].point.Fr) > 0, i < 5) << i << ": grid first, then refinement";
    EXPECT_EQ(c.summary[i].job_index, i);
    EXPECT_EQ(c.summary[i].status, RunStatus::completed);
  }
  for (std::size_t i = 5; i < c.summary.size(); ++i)
    EXPECT_NEAR(std::fmod(c.summary[i].point.Fr + 1e-9, 0.025), 0.0, 2e-9) << "a midpoint of the 0.05 grid";
  const std::size_t refined = c.summary.size();
  r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "--resume"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_store(out, true).summary.size(), refined) << r.err;
  // Shards, tolerances out of their axis's range, axes that are not refined, no number.
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--refine", "Fr=0.01", "--shard", "1/2"}, {"--refine", "Fr=0"}, {"--refine", "lambda_over_L=30"},
           {"--refine", "Fr=0.01,heading_deg=5"}, {"--refine", "Fr=abc"}, {"--refine", "Fr"}, {"--refine", "Frr=0.1"}}) {
    std::vector<std::string> a = {"sweep", (d / "spec.json").string(), "-o", (d / "bad.h5").string()};
    a.insert(a.end(), args.begin(), args.end());
    r = run_broach(a, d);
    EXPECT_EQ(r.code, 2) << args[1] << ": " << r.err;
    EXPECT_NE(r.err.find(args.size() > 2 ? "--shard" : "--refine"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "bad.h5"));
  }
}

TEST(SweepCli, RefineAlongWaveLengthBisectsTheLambdaIntervalsAndMapsListTheirBoundaries) {
  const auto d = scratch();
  write_text(d / "spec.json", std::string(R"({"case": ")") + kCase + R"(",
    "grid": {"Fr": [0.4], "H_over_lambda": [0.06], "lambda_over_L": [1.0, 1.5, 2.0], "heading_deg": [0]},
    "run": {"duration_s": 30}})");
  const fs::path out = d / "r.h5";
  auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "-j2", "--refine",
                       "lambda_over_L=0.125"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto c = read_store(out, true);
  ASSERT_GT(c.summary.size(), 3u) << "the labels change along lambda/L at Fr 0.4 (the test's premise)";
  for (std::size_t i = 3; i < c.summary.size(); ++i) {
    EXPECT_EQ(c.summary[i].point.Fr, 0.4);
    EXPECT_NEAR(std::fmod(c.summary[i].point.lambda_over_L + 1e-9, 0.125), 0.0, 2e-9) << "a midpoint of the 0.5 grid";
    EXPECT_NE(std::fmod(c.summary[i].point.lambda_over_L + 1e-9, 0.5), 0.0);
  }
  // A resume without --refine keeps the runs off the grid in lambda/L.
  r = run_broach({"sweep", (d / "spec.json").string(), "-o", out.string(), "--resume"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_store(out, true).summary.size(), c.summary.size()) << r.err;
  r = run_broach({"maps", out.string(), "--out", (d / "m").string(), "--no-plots"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = read_text(d / "m" / "boundaries_along_lambda_over_L.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "variant,heading_deg,Fr,H_over_lambda,kind,from,to,lambda_over_L,lambda_over_L_below,"
            "lambda_over_L_above,rule");
  // Every boundary bracketed to the tolerance, except U0 = c (known exactly, not bisected).
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  int boundaries = 0;
  while (std::getline(rows, row)) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 11u) << row;
    if (f[5].empty() || f[10] == "U0 = c") continue;
    ++boundaries;
    EXPECT_LE(std::stod(f[9]) - std::stod(f[8]), 0.125 + 1e-12) << row;
  }
  EXPECT_GT(boundaries, 0) << csv;
}

TEST(SweepCli, AnOutputFolderThatCannotBeWrittenIsExitTwoNotALockHeldByAnother) {
  const auto d = scratch();
  write_text(d / "spec.json", tiny_spec());
  write_text(d / "not_a_folder", "x");
  const auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "not_a_folder" / "x.h5").string()}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("writable"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("another sweep"), std::string::npos) << r.err;
}

TEST(SweepCli, DryRunPrintsTheJobCountAndAnEstimateAndWritesNothing) {
  const auto d = scratch();
  write_text(d / "spec.json", tiny_spec());
  const auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "x.h5").string(), "--dry-run", "-j2",
                             "--shard", "1/2"}, d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("8 jobs in the spec, 4 in shard 1/2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("estimated wall time: "), std::string::npos) << r.out;
  EXPECT_TRUE(only_spec_files_in(d));
}

TEST(SweepCli, PlainProgressLinesWhenStderrIsNotATerminalAndAFinalCount) {
  const auto d = scratch();
  write_text(d / "spec.json", tiny_spec());
  const auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "p.h5").string(), "-j2"}, d);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "a bar drawn into a file";
  EXPECT_NE(r.err.find("8/8 runs (100%)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("8 of 8 runs in"), std::string::npos) << r.err;
}

// --forces: every run's wrench columns beside a trace that is bit for bit the trace of the
// same sweep without them; the plain sweep's runs have no force data; the labels of
// `broach classify` are the same on both (the classifier reads only the trace); a store
// written with --forces is not resumed without it (a different spec key).
TEST(SweepCli, ForcesOptionStoresEachRunsWrenchesBesideAnUnchangedTrace) {
  const auto d = scratch();
  write_text(d / "spec.json", tiny_spec());
  const auto plain = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "plain.h5").string(), "-j2"}, d);
  ASSERT_EQ(plain.code, 0) << plain.err;
  const auto forces = run_broach(
      {"sweep", (d / "spec.json").string(), "-o", (d / "forces.h5").string(), "-j2", "--forces"}, d);
  ASSERT_EQ(forces.code, 0) << forces.err;
  const StoreContents a = read_store(d / "plain.h5", true), b = read_store(d / "forces.h5", true);
  ASSERT_EQ(a.summary.size(), b.summary.size());
  EXPECT_EQ(a.channel_names, b.channel_names);  // /channels: the trace's columns only
  for (std::size_t i = 0; i < a.summary.size(); ++i) {
    const RunRecord& p = a.runs.at(a.summary[i].job_id);
    const RunRecord& q = b.runs.at(b.summary[i].job_id);
    EXPECT_NE(p.job_id, q.job_id);  // "forces" is part of the id
    ASSERT_EQ(p.status, q.status);
    ASSERT_EQ(p.rows, q.rows);
    ASSERT_EQ(p.trace.size(), q.trace.size());
    EXPECT_EQ(std::memcmp(p.trace.data(), q.trace.data(), p.trace.size() * sizeof(double)), 0)
        << "trace of job " << i << " differs with --forces";
    EXPECT_TRUE(p.force_names.empty() && p.forces.empty());
    ASSERT_FALSE(q.force_names.empty());
    EXPECT_EQ(q.forces.size(), q.rows * q.force_names.size());
    EXPECT_EQ(q.force_units.size(), q.force_names.size());
    EXPECT_EQ(std::set<std::string>(q.force_names.begin(), q.force_names.end()).size(),
              q.force_names.size());
    EXPECT_EQ(q.force_names.front(), "froude_krylov_hydrostatic_X");
    EXPECT_EQ(q.force_names.back(), "coriolis_N");
  }
  const auto ca = run_broach({"classify", (d / "plain.h5").string()}, d);
  ASSERT_EQ(ca.code, 0) << ca.err;
  const auto cb = run_broach({"classify", (d / "forces.h5").string()}, d);
  ASSERT_EQ(cb.code, 0) << cb.err;
  const auto labels = [](const std::string& out) {  // the table without its last line (file name)
    return out.substr(0, out.rfind("runs labelled"));
  };
  EXPECT_EQ(labels(ca.out), labels(cb.out));
  const auto resume = run_broach(
      {"sweep", (d / "spec.json").string(), "-o", (d / "forces.h5").string(), "--resume"}, d);
  EXPECT_EQ(resume.code, 2);
  EXPECT_NE(resume.err.find("--forces"), std::string::npos) << resume.err;
}

TEST(SweepCli, MergeCombinesShardsAndRefusesMismatchedSpecsWithCode2) {
  const auto d = scratch();
  write_text(d / "spec.json", tiny_spec());
  for (const char* k : {"1/2", "2/2"}) {
    const auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / (std::string("s") + k[0] + ".h5")).string(),
                               "--shard", k, "-j1"}, d);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  auto r = run_broach({"sweep", (d / "spec.json").string(), "-o", (d / "all.h5").string(), "-j2"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_broach({"merge", (d / "s1.h5").string(), (d / "s2.h5").string(), "-o", (d / "m.h5").string()}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  expect_same_results(d / "all.h5", d / "m.h5");
  write_text(d / "other.json", tiny_spec("", "[0.3, 0.5]", 3));
  r = run_broach({"sweep", (d / "other.json").string(), "-o", (d / "o.h5").string(), "-j2"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_broach({"merge", (d / "s1.h5").string(), (d / "o.h5").string(), "-o", (d / "bad.h5").string()}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("different sweep"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "bad.h5"));
}

}  // namespace
}  // namespace broach::sweep::test
