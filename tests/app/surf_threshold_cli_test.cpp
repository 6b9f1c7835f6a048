// `broach surf-threshold` and `broach quasi-steady` end to end, through the built
// executable: the --json shape of docs/surf-threshold.md and its values against the
// library, the case mode, and bad input (exit code 2 with a message naming the key or
// option).
#include <gtest/gtest.h>

#include "tests/spawn.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/surge/surge_model.hpp"

namespace broach {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBroach = BROACH_BINARY_DIR "/broach";
const std::string kCase = BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json";

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

Outcome run(const std::string& args) {
  std::vector<std::string> argv{kBroach};
  for (auto& w : broach::testing::split_words(args)) argv.push_back(std::move(w));
  const broach::testing::Ran ran = broach::testing::run(argv);
  return {ran.exit_code, ran.out, ran.err};
}

fs::path write_model(const std::string& name, const json& j) {
  const fs::path p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".json");
  std::ofstream(p) << j.dump();
  return p;
}

json craft_sized_model() {
  return {{"mass_kg", 39900},         {"added_mass_kg", 2000},        {"length_m", 18.5},
          {"resistance_coeffs", {0, 800, 120}}, {"thrust_coeffs", {240, -120, 0}},
          {"wave_force_amplitude_N", 5000}, {"wavelength_m", 29.6},      {"g", 9.81}};
}

TEST(SurfThresholdCli, SurgeModelJsonHasIssueSixShapeAndLibraryValues) {
  const fs::path p = write_model("surge_ok", craft_sized_model());
  const Outcome o = run("surf-threshold --surge-model '" + p.string() + "' --json");
  fs::remove(p);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_EQ(j.size(), 3u) << o.out;
  const surge::SurgeThresholds t = surge::surge_thresholds([&] {
    surge::SurgeModel m;
    m.mass_kg = 39900;
    m.added_mass_kg = 2000;
    m.length_m = 18.5;
    m.resistance_coeffs = {0, 800, 120};
    m.tau0 = 240;
    m.tau1 = -120;
    m.wave_force_amplitude_N = 5000;
    m.wavelength_m = 29.6;
    return m;
  }());
  for (const auto& [key, ref] : {std::pair{"saddle_node", t.saddle_node}, std::pair{"heteroclinic", t.heteroclinic},
                                 std::pair{"melnikov", t.melnikov}}) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_EQ(j[key].size(), 2u) << key;
    EXPECT_NEAR(j[key]["n"].get<double>(), ref.n, 1e-9 * ref.n) << key;
    EXPECT_NEAR(j[key]["Fr"].get<double>(), ref.Fr, 1e-9) << key;
  }
  EXPECT_LT(j["saddle_node"]["Fr"].get<double>(), j["heteroclinic"]["Fr"].get<double>());
}

TEST(SurfThresholdCli, NonPositiveMassAndWavelengthExitTwoNamingTheKeys) {
  json m = craft_sized_model();
  m["mass_kg"] = -5;
  m["wavelength_m"] = 0;
  const fs::path p = write_model("surge_bad", m);
  const Outcome o = run("surf-threshold --surge-model '" + p.string() + "' --json");
  fs::remove(p);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_TRUE(o.out.empty()) << o.out;
  EXPECT_NE(o.err.find("/mass_kg: mass must be > 0"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/wavelength_m: wavelength must be > 0"), std::string::npos) << o.err;
}

TEST(SurfThresholdCli, NoSurfRidingEquilibriaExitTwo) {
  json m = craft_sized_model();
  m["wave_force_amplitude_N"] = 0;
  const fs::path p = write_model("surge_noeq", m);
  Outcome o = run("surf-threshold --surge-model '" + p.string() + "'");
  fs::remove(p);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("no surf-riding equilibria"), std::string::npos) << o.err;
  // A jet that cannot reach the celerity: R grows too fast for any setting? No: thrust
  // that falls with the setting (tau0 <= 0).
  m = craft_sized_model();
  m["thrust_coeffs"] = {-1, 0, 0};
  const fs::path p2 = write_model("surge_nothrust", m);
  o = run("surf-threshold --surge-model '" + p2.string() + "'");
  fs::remove(p2);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("thrust_coeffs"), std::string::npos) << o.err;
}

TEST(SurfThresholdCli, CaseModeAndBadOptions) {
  Outcome o = run("surf-threshold '" + kCase + "' --lambda-over-L 0 --H-over-lambda 0.06");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--lambda-over-L"), std::string::npos) << o.err;
  o = run("surf-threshold '" + kCase + "' --lambda-over-L 1.2 --H-over-lambda 0.06 --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j.size(), 3u);
  const double fr = j["heteroclinic"]["Fr"].get<double>();
  EXPECT_GT(fr, j["saddle_node"]["Fr"].get<double>());
  EXPECT_LT(fr, 1.2 / 1.2 * std::sqrt(1.2 / (2 * 3.141592653589793)));  // below Fr of the celerity
  o = run("surf-threshold '" + kCase + "' --lambda-over-L 1.0:2.0:3 --H-over-lambda 0.06 --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json a = json::parse(o.out);
  ASSERT_TRUE(a.is_array());
  EXPECT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a[1]["lambda_over_L"].get<double>(), 1.5);
}

TEST(QuasiSteadyCli, BadInputExitTwo) {
  const Outcome o = run("quasi-steady '" + kCase + "' --Fr -1 --heading-deg 95 --out /tmp/never_written_qs");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--Fr"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--heading-deg"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists("/tmp/never_written_qs"));
}

}  // namespace
}  // namespace broach
