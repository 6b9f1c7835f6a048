#pragma once
// Synthetic sweep stores for the postproc tests, written with the store's own writer
// (sweep::write_part + sweep::write_store), so they are byte-for-byte the format a sweep
// leaves. Each run's trace is closed-form: a constant speed along the wave with one spike
// (so the mean and the peak over the settled part are known exactly), and optionally a
// heading deviation growing at an increasing rate with the nozzle at its maximum (a broach).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "postproc/run_params.hpp"
#include "solver/simulation.hpp"
#include "sweep/store.hpp"

namespace broach::postproc::testing {

namespace fs = std::filesystem;

inline const std::string kCaseFile = BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json";

inline std::string case_text() {
  std::ifstream in(kCaseFile, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh folder under the build tree, named after the running test.
inline fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::path(BROACH_BINARY_DIR) / "test-scratch" / "postproc" /
               (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// What a synthetic run does, as fractions of the wave celerity c.
struct Behaviour {
  double mean_over_c = 0.5;    ///< u_wave = this · c at every sample but one
  double peak_over_c = 0.5;    ///< ... and this · c at one sample of the settled part
  bool hold_position = false;  ///< ξ/λ constant (a captured run); else it drifts with u − c
  double max_dev_deg = 0;      ///< heading deviation reached at the end (0: none)
  bool broach = false;         ///< deviation growing ever faster with the nozzle at +δmax
  std::string status = "completed";
};

struct SyntheticRun {
  std::string variant = "bare";
  double Fr = 0.3, H_over_lambda = 0.06, lambda_over_L = 1.0, heading_deg = 0;
  Behaviour b;
};

/// The trace of one run: 20 s at 0.1 s (201 samples), SI, the store's channel layout.
inline sweep::RunRecord synthetic_record(const SyntheticRun& r, const sweep::RunConstants& k,
                                         std::size_t index, const std::string& id) {
  sweep::RunRecord rec;
  rec.job_index = index;
  rec.job_id = id;
  rec.point = {r.variant, r.Fr, r.H_over_lambda, r.lambda_over_L, r.heading_deg};
  rec.status = parse_run_status(r.b.status);
  rec.end_time_s = 20;
  rec.dt_s = 0.1;
  rec.steps = 200;
  rec.constants = k;
  const double c = k.celerity_mps;
  const double lambda = k.wave_length_m;
  const double set = r.heading_deg * std::acos(-1.0) / 180;
  const double dmax = k.max_deflection_rad;
  const double dev_end = r.b.max_dev_deg * std::acos(-1.0) / 180;
  rec.rows = 201;
  rec.channels = kChannels;
  rec.trace.assign(rec.rows * rec.channels, 0.0);
  double xi = 0.25;
  for (std::size_t i = 0; i < rec.rows; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    double* row = &rec.trace[i * rec.channels];
    const auto at = [&](Channel ch) -> double& { return row[static_cast<int>(ch)]; };
    const double u = (i == 190 ? r.b.peak_over_c : r.b.mean_over_c) * c;
    if (i > 0 && !r.b.hold_position) xi += (u - c) * 0.1 / lambda;
    // Deviation s(t) = dev_end (t/20)^2 (broach: r and dr/dt grow) or dev_end (t/20)
    // with a constant rate (no yaw acceleration).
    const double s = r.b.broach ? dev_end * (t / 20) * (t / 20) : dev_end * (t / 20);
    const double rate = r.b.broach ? 2 * dev_end * t / 400 : dev_end / 20;
    at(Channel::t) = t;
    at(Channel::u_wave) = u;
    at(Channel::u) = u;
    at(Channel::yaw) = set + s;
    at(Channel::heading_dev) = s;
    at(Channel::yaw_rate_e) = rate;
    at(Channel::r) = rate;
    at(Channel::nozzle) = r.b.max_dev_deg > 0 ? dmax : 0.0;
    at(Channel::xi_over_lambda) = xi - std::floor(xi);
  }
  return rec;
}

/// Writes a compacted store of these runs at `out` (job order = the order given). Each run
/// carries its constants (those of the KNRM case), or none when `with_constants` is false,
/// as a store written before runs stored them.
inline void write_synthetic_store(const fs::path& out, const std::vector<SyntheticRun>& runs,
                                  bool with_constants = true) {
  sweep::StoreHeader h;
  h.spec_canonical = "{}";
  h.spec_key = "0000000000000000";
  h.spec_source = "{}";
  h.case_text = case_text();
  h.case_path = kCaseFile;
  h.solver_version = "test";
  h.git_commit = "test";
  h.state = "complete";
  std::vector<sweep::Job> jobs;
  std::map<std::string, sweep::RunLocation> locs;
  const fs::path parts = sweep::StorePaths{out}.parts();
  fs::create_directories(parts);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    char id[17];
    std::snprintf(id, sizeof id, "%016zx", i + 1);
    sweep::Job j;
    j.index = i;
    j.id = id;
    j.point = {runs[i].variant, runs[i].Fr, runs[i].H_over_lambda, runs[i].lambda_over_L, runs[i].heading_deg};
    jobs.push_back(j);
    if (runs[i].b.status == "pending") continue;
    sweep::RunRecord rec = synthetic_record(runs[i], constants_from_case(case_text(), j.point), i, j.id);
    if (!with_constants) rec.constants = {};
    locs.emplace(j.id, sweep::write_part(parts, rec));
  }
  sweep::write_store(out, h, jobs, locs, /*embed=*/true);
  fs::remove_all(parts);
}

/// A (Fr x lambda/L) map at H/lambda 0.06, heading `heading_deg`, whose behaviour at each
/// point is given by `f`.
inline std::vector<SyntheticRun> synthetic_map(
    const std::vector<double>& Frs, const std::vector<double>& lambdas, double heading_deg,
    const std::function<Behaviour(double Fr, double lambda_over_L)>& f,
    const std::string& variant = "bare") {
  std::vector<SyntheticRun> out;
  for (double Fr : Frs)
    for (double L : lambdas) {
      SyntheticRun r;
      r.variant = variant;
      r.Fr = Fr;
      r.lambda_over_L = L;
      r.heading_deg = heading_deg;
      r.b = f(Fr, L);
      out.push_back(r);
    }
  return out;
}

}  // namespace broach::postproc::testing
