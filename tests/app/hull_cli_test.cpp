// `broach hull` end to end, through the built executable: Table 1 at equilibrium (the
// paper's particulars within 2%), the variants side by side, mesh mode against closed
// forms and against the case's own equilibrium, the documented examples of docs/cli.md,
// and bad input (exit code 2, one message naming the JSON path, option or panel, and no
// output file).
#include <gtest/gtest.h>

#include "tests/spawn.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "solver/geometry/mesh_io.hpp"

namespace broach {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBroach = BROACH_BINARY_DIR "/broach";
const std::string kSource = BROACH_SOURCE_DIR;
const std::string kCase = BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json";

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// A path in single quotes for the shell.
std::string q(const fs::path& p) {
  std::string s(1, '\'');
  s.append(p.string());
  s.push_back('\'');
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Each test gets its own scratch directory, removed afterwards.
class HullCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("broach_hull_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Runs `broach hull ARGS` in `cwd` (default: the scratch directory).
  Outcome broach(const std::string& args, const fs::path& cwd = {}) const {
    std::vector<std::string> argv{kBroach, "hull"};
    for (auto& w : broach::testing::split_words(args)) argv.push_back(std::move(w));
    const broach::testing::Ran ran = broach::testing::run(argv, cwd.empty() ? dir_ : cwd);
    Outcome r;
    r.exit_code = ran.exit_code;
    r.out = ran.out;
    r.err = ran.err;
    return r;
  }

  json broach_json(const std::string& args) const {
    const Outcome r = broach(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  }

  // A copy of the KNRM case with `edit` applied, written to the scratch directory.
  std::string edited_case(const std::function<void(json&)>& edit) const {
    json j = json::parse(slurp(kCase));
    edit(j);
    const fs::path p = dir_ / "edited.json";
    std::ofstream(p) << j.dump(2);
    return p.string();
  }

  // Bad input: exit code 2, nothing on stdout, `expected` in the message, no file at `output`.
  void expect_rejected(const std::string& args, const std::string& expected,
                       const fs::path& output) const {
    const Outcome r = broach(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos)
        << "message should name " << expected << ", got:\n"
        << r.err;
    EXPECT_EQ(r.err.rfind("broach: error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << "partial output:\n" << r.out;
    EXPECT_FALSE(fs::exists(output)) << output;
    EXPECT_FALSE(fs::exists(output.string() + ".partial")) << output;
  }

  fs::path dir_;
};

// ---- meshes written by the tests -------------------------------------------------------

using P = std::array<double, 3>;
using Tri = std::array<P, 3>;

// Box [x0, x0+L] x [-B/2, B/2] x [z0, z0+D] as 12 outward triangles (anticlockwise seen
// from outside).
std::vector<Tri> box_triangles(double L, double B, double D, double x0, double z0) {
  const double x1 = x0 + L, y0 = -B / 2, y1 = B / 2, z1 = z0 + D;
  auto quad = [](P a, P b, P c, P d) { return std::vector<Tri>{{a, b, c}, {a, c, d}}; };
  std::vector<Tri> t;
  auto add = [&](std::vector<Tri> q) { t.insert(t.end(), q.begin(), q.end()); };
  add(quad({x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}));  // bottom, normal -z
  add(quad({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}));  // top, +z
  add(quad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}));  // starboard, -y
  add(quad({x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}));  // port, +y
  add(quad({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}));  // aft, -x
  add(quad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}));  // fwd, +x
  return t;
}

void write_ascii_stl(const fs::path& p, const std::vector<Tri>& tris) {
  std::ofstream f(p);
  f << "solid box\n";
  for (const auto& t : tris) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& v : t) f << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid box\n";
}

// ---- Table 1 ----------------------------------------------------------------------------

// Reference: Table 1 of the paper (KNRM Concept 2 as tested, bare hull): displacement
// 39.9 t in sea water 1025 kg/m3, T 1.17 m, LCG 6.89 m from the AP with level trim (so
// LCB = LCG), wetted surface 78.6 m2, GM 1.46 m, Lpp 18.50 m; Loa 21.00 m and Boa 6.35 m
// as documented (Boa over the tube). Tolerance 2% (docs/validation.md, hydrostatics).
TEST_F(HullCli, BareCaseJsonFloatsAtTable1ParticularsWithin2Percent) {
  const json j = broach_json(q(kCase) + " --json");
  EXPECT_EQ(j["variant"], "bare");
  auto near = [&](const char* key, double table1) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_NEAR(j[key].get<double>(), table1, 0.02 * table1) << key;
  };
  near("displacement_t", 39.9);
  near("T_m", 1.17);
  near("LCG_from_AP_m", 6.89);
  near("LCB_m", 6.89);
  near("wetted_surface_m2", 78.6);
  near("GM_T_m", 1.46);
  near("Lpp_m", 18.50);
  near("Loa_m", 21.00);
  near("Boa_m", 6.35);
  EXPECT_NEAR(j["trim_deg"].get<double>(), 0.0, 0.1);
  // Sea water: displacement is rho V.
  EXPECT_NEAR(j["displacement_t"].get<double>(), 1.025 * j["volume_m3"].get<double>(), 1e-9);
  // Every key the issue asks for, with its unit in the name.
  for (const char* k :
       {"volume_m3", "displacement_t", "LCB_m", "z_B_m", "waterplane_area_m2", "wetted_surface_m2",
        "BM_T_m", "BM_L_m", "GM_T_m", "GM_L_m", "Lpp_m", "Loa_m", "Boa_m", "T_m", "LCG_from_AP_m",
        "draft_AP_m", "draft_FP_m", "draft_midship_m", "LCF_m"})
    EXPECT_TRUE(j.contains(k) && j[k].is_number()) << k;
  // GM_T = KB + BM_T - KG.
  EXPECT_NEAR(j["GM_T_m"].get<double>(),
              j["z_B_m"].get<double>() + j["BM_T_m"].get<double>() - j["KG_m"].get<double>(), 1e-9);
}

// The GZ curve: 0 to 90 deg at least every 10 deg, zero upright, positive (righting) for
// this self-righting hull throughout, with its initial slope GM (dGZ/dphi at 0 = GM_T;
// checked on the 5 deg chord, within 5%).
TEST_F(HullCli, GZCurveRunsFrom0To90DegWithInitialSlopeGM) {
  const json j = broach_json(q(kCase) + " --json");
  const json& gz = j["GZ"];
  ASSERT_TRUE(gz.is_array());
  ASSERT_GE(gz.size(), 10u);
  EXPECT_EQ(gz.front()["heel_deg"].get<double>(), 0.0);
  EXPECT_EQ(gz.back()["heel_deg"].get<double>(), 90.0);
  for (std::size_t i = 1; i < gz.size(); ++i) {
    EXPECT_LE(gz[i]["heel_deg"].get<double>() - gz[i - 1]["heel_deg"].get<double>(), 10.0);
    EXPECT_GT(gz[i]["GZ_m"].get<double>(), 0.0) << gz[i]["heel_deg"];
  }
  EXPECT_NEAR(gz.front()["GZ_m"].get<double>(), 0.0, 1e-6);
  const double slope =
      gz[1]["GZ_m"].get<double>() / (gz[1]["heel_deg"].get<double>() * std::numbers::pi / 180);
  EXPECT_NEAR(slope, j["GM_T_m"].get<double>(), 0.05 * j["GM_T_m"].get<double>());
}

// The text output is the naval architect's table: quantities with their units, the
// Boa note, and the GZ table.
TEST_F(HullCli, TextOutputListsParticularsWithUnitsAndTheGZTable) {
  const Outcome r = broach(q(kCase));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s :
       {"Particulars", "Loa", "Lpp", "Boa", "over the fender tube", "Displacement", "LCG from AP",
        "Wetted surface", "GM_T", "BM_L", "Draft at AP", "Draft at FP", "GZ curve", "heel deg"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(r.out.find("m2"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// ---- variants --------------------------------------------------------------------------

// Expected directions (cases/knrm-concept2/README.md): every appendage adds its mass, so
// displacement rises; skegs change GM by less than 0.02 m (weight low down, GM > T) and
// add wetted surface; their volume low down raises GZ at 30-50 deg; the tube is high and
// dry upright, so GM falls, and its buoyancy raises GZ by more than 5% from 20 to 60 deg.
TEST_F(HullCli, VariantAllShowsSkegsAndTubeChangingDisplacementGMAndGZInExpectedDirections) {
  const json j = broach_json(q(kCase) + " --variant all --json");
  for (const char* v : {"bare", "skegs", "tube", "skegs+tube"}) ASSERT_TRUE(j.contains(v)) << v;
  auto val = [&](const char* v, const char* k) { return j[v][k].get<double>(); };
  auto gz = [&](const char* v, double heel) {
    for (const auto& p : j[v]["GZ"])
      if (std::abs(p["heel_deg"].get<double>() - heel) < 1e-9) return p["GZ_m"].get<double>();
    ADD_FAILURE() << "no GZ at " << heel << " deg for " << v;
    return 0.0;
  };
  EXPECT_GT(val("skegs", "displacement_t"), val("bare", "displacement_t"));
  EXPECT_GT(val("tube", "displacement_t"), val("bare", "displacement_t"));
  EXPECT_GT(val("skegs+tube", "displacement_t"),
            std::max(val("skegs", "displacement_t"), val("tube", "displacement_t")));
  EXPECT_LT(val("skegs", "KG_m"), val("bare", "KG_m"));
  EXPECT_LT(std::abs(val("skegs", "GM_T_m") - val("bare", "GM_T_m")), 0.02);
  EXPECT_GT(val("skegs", "wetted_surface_m2"), val("bare", "wetted_surface_m2") + 4.0);
  EXPECT_LT(val("tube", "GM_T_m"), val("bare", "GM_T_m"));
  EXPECT_GT(val("tube", "KG_m"), val("bare", "KG_m"));
  for (double h : {30.0, 40.0, 50.0}) EXPECT_GT(gz("skegs", h), gz("bare", h)) << h;
  for (double h : {20.0, 30.0, 40.0, 50.0, 60.0}) {
    EXPECT_GT(gz("tube", h), 1.05 * gz("bare", h)) << h;
    EXPECT_GT(gz("skegs+tube", h), gz("skegs", h)) << h;
  }
  // The particulars of the hull do not depend on the variant.
  for (const char* v : {"skegs", "tube", "skegs+tube"}) {
    EXPECT_EQ(val(v, "Lpp_m"), val("bare", "Lpp_m"));
    EXPECT_EQ(val(v, "Boa_m"), val("bare", "Boa_m"));
  }
}

// Side by side in text: one column per variant.
TEST_F(HullCli, VariantAllTextHasOneColumnPerVariant) {
  const Outcome r = broach(q(kCase) + " --variant all");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.out.find("quantity");
  ASSERT_NE(at, std::string::npos);
  std::istringstream header(r.out.substr(at, r.out.find('\n', at) - at));
  std::vector<std::string> words;
  for (std::string w; header >> w;) words.push_back(w);
  const std::vector<std::string> expected{"quantity", "unit",       "bare",
                                          "skegs",    "skegs+tube", "tube"};
  EXPECT_EQ(words, expected);  // the case's variants (nlohmann::json keeps them sorted by name)
}

// --variant all --export FILE.ext writes FILE-<variant>.ext for each variant, not FILE.ext.
TEST_F(HullCli, VariantAllExportWritesOneMeshFilePerVariant) {
  const json j = broach_json(q(kCase) + " --variant all --json --export " + q(path("hull.vtk")));
  EXPECT_FALSE(fs::exists(path("hull.vtk")));
  for (const char* v : {"bare", "skegs", "tube", "skegs+tube"}) {
    const fs::path p = path(std::string("hull-") + v + ".vtk");
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_EQ(j[v]["exported_file"], p.string());
    EXPECT_EQ(slurp(p).rfind("# vtk DataFile", 0), 0u) << p;
  }
}

// --panels-along changes the resolution the case is lofted at; 30 and 60 panels agree on
// S and GM within 0.3% (README: 78.67 / 78.60 m2, 1.461 / 1.460 m).
TEST_F(HullCli, PanelsAlongRefinesTheMeshWithoutChangingTheParticulars) {
  const json a = broach_json(q(kCase) + " --json --panels-along 30");
  const json b = broach_json(q(kCase) + " --json");
  EXPECT_EQ(a["panels_along"], 30);
  EXPECT_EQ(b["panels_along"], 60);
  EXPECT_LT(a["panels"].get<int>(), b["panels"].get<int>());
  EXPECT_NEAR(a["wetted_surface_m2"].get<double>() / b["wetted_surface_m2"].get<double>(), 1.0,
              3e-3);
  EXPECT_NEAR(a["GM_T_m"].get<double>() / b["GM_T_m"].get<double>(), 1.0, 3e-3);
}

// ---- mesh mode -------------------------------------------------------------------------

// A box of L x B floating at draft T (z = 0 the waterline): V = L B T, B at
// (x0 + L/2, 0, -T/2), A_wp = L B, S = L B + 2 (L + B) T, BM_T = B^2/(12 T),
// BM_L = L^2/(12 T). Results in the file's coordinates.
TEST_F(HullCli, MeshModeBoxStlMatchesClosedFormHydrostatics) {
  const double L = 10, B = 4, D = 3, T = 1, x0 = 2;
  write_ascii_stl(path("box.stl"), box_triangles(L, B, D, x0, -T));
  const json j = broach_json("--mesh '" + path("box.stl").string() + "' --json");
  EXPECT_NEAR(j["volume_m3"].get<double>(), L * B * T, 1e-9);
  EXPECT_NEAR(j["displacement_t"].get<double>(), 1.025 * L * B * T, 1e-9);
  EXPECT_NEAR(j["LCB_m"].get<double>(), x0 + L / 2, 1e-9);
  EXPECT_NEAR(j["z_B_m"].get<double>(), -T / 2, 1e-9);
  EXPECT_NEAR(j["waterplane_area_m2"].get<double>(), L * B, 1e-9);
  EXPECT_NEAR(j["LCF_m"].get<double>(), x0 + L / 2, 1e-9);
  EXPECT_NEAR(j["wetted_surface_m2"].get<double>(), L * B + 2 * (L + B) * T, 1e-9);
  EXPECT_NEAR(j["BM_T_m"].get<double>(), B * B / (12 * T), 1e-9);
  EXPECT_NEAR(j["BM_L_m"].get<double>(), L * L / (12 * T), 1e-9);
  EXPECT_FALSE(j.contains("GZ"));  // a mesh alone has no centre of gravity
}

// --mesh-quality on a box of 10 x 4 x 3 m, two triangles per face: 12 panels, the most
// elongated the halves of a 10 x 3 face, AR = √3 (10² + 3²)/(4 · 15) (mesh_quality.hpp),
// named as in the file; the smallest the halves of a 4 x 3 face, 6 m².
TEST_F(HullCli, MeshQualityOfABoxGivesItsClosedFormAspectRatiosAndNamesTheFacets) {
  write_ascii_stl(path("box.stl"), box_triangles(10, 4, 3, 2, -1));
  const json j = broach_json("--mesh '" + path("box.stl").string() + "' --mesh-quality --json");
  EXPECT_EQ(j["mesh_panels"].get<double>(), 12);
  EXPECT_NEAR(j["mesh_aspect_max"].get<double>(), std::sqrt(3.0) * 109.0 / 60.0, 1e-9);
  EXPECT_NEAR(j["mesh_area_min_mm2"].get<double>(), 6e6, 1e-3);
  EXPECT_EQ(j["mesh_too_elongated"].get<double>(), 0);
  EXPECT_EQ(j["mesh_too_small"].get<double>(), 0);
  const auto& worst = j["mesh_worst_panels"];
  EXPECT_TRUE(worst["meets_limits"].get<bool>());
  EXPECT_NE(worst["most_elongated"][0]["panel"].get<std::string>().find("facet"), std::string::npos)
      << worst.dump();
}

// A WAMIT GDF wetted-surface mesh (open along z = 0, no lid) of the same box gives the
// same volume: the waterline closes it.
TEST_F(HullCli, MeshModeGdfOpenAtTheWaterlineIsClosedByTheWaterplane) {
  const double L = 10, B = 4, T = 1, x0 = 2;
  std::vector<Tri> wet;
  for (const Tri& t :
       box_triangles(L, B, 2 * T, x0, -T))  // top face at z = +T dropped, sides cut at 0
    if (t[0][2] < T || t[1][2] < T || t[2][2] < T) wet.push_back(t);
  // Flatten the sides onto z in [-T, 0]: move every top vertex (z = T) down to z = 0.
  std::ofstream f(path("box.gdf"));
  f << "box wetted surface, test\n1.0 9.80665\n0 0\n" << wet.size() << "\n";
  for (Tri t : wet) {
    for (auto& v : t) v[2] = std::min(v[2], 0.0);
    for (int k : {0, 1, 2, 2}) f << t[k][0] << " " << t[k][1] << " " << t[k][2] << "\n";
  }
  f.close();
  const json j = broach_json("--mesh '" + path("box.gdf").string() + "' --json");
  EXPECT_NEAR(j["volume_m3"].get<double>(), L * B * T, 1e-9);
  EXPECT_NEAR(j["waterplane_area_m2"].get<double>(), L * B, 1e-9);
  EXPECT_NEAR(j["BM_T_m"].get<double>(), B * B / (12 * T), 1e-9);
  EXPECT_EQ(j["format"], "gdf");
}

// The case's exported STL, moved so that its equilibrium waterline is z = 0 (rotated by
// the trim about the AP baseline point and lowered by the draft at the AP), gives back
// through --mesh the case's volume and waterplane area (float32 STL: 1e-4). The wetted
// surface is not compared: STL does not keep the flag of internal (contact) faces.
TEST_F(HullCli, ExportedStlRepositionedAtEquilibriumGivesBackTheCaseVolume) {
  const fs::path stl = path("craft.stl");
  const json c = broach_json(q(kCase) + " --variant skegs+tube --json --export " + q(stl));
  ASSERT_TRUE(fs::exists(stl));
  const MeshFile exported = read_stl(stl.string());
  const double trim = c["trim_deg"].get<double>() * std::numbers::pi / 180;
  Eigen::Isometry3d X =
      Eigen::Isometry3d::Identity();  // hull frame -> water frame, as FloatingPose
  X.linear() = Eigen::AngleAxisd(-trim, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, 0, -c["draft_AP_m"].get<double>());
  write_stl(transformed(exported.mesh, X), path("at_rest.stl").string());
  const json m = broach_json("--mesh '" + path("at_rest.stl").string() + "' --json");
  EXPECT_NEAR(m["volume_m3"].get<double>() / c["volume_m3"].get<double>(), 1.0, 1e-4);
  EXPECT_NEAR(m["waterplane_area_m2"].get<double>() / c["waterplane_area_m2"].get<double>(), 1.0,
              1e-4);
  EXPECT_NEAR(m["LCB_m"].get<double>(), c["LCB_m"].get<double>(),
              1e-3);  // trim ~0.02 deg: x_w ~ x_h
}

// --export FILE.stl writes a closed binary STL that the mesh check accepts.
TEST_F(HullCli, ExportedStlIsAValidClosedMesh) {
  const Outcome r = broach(q(kCase) + " --export " + q(path("bare.stl")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mesh written to " + path("bare.stl").string()), std::string::npos);
  // Re-reading it in mesh mode as it lies in the hull frame (baseline at z = 0): the
  // check passes and, the hull being above the "waterline", mesh mode says so (exit 2).
  const Outcome m = broach("--mesh " + q(path("bare.stl")));
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("wholly above z = 0"), std::string::npos) << m.err;
}

// ---- docs/cli.md -------------------------------------------------------------------------

// Every ```console block of docs/cli.md that starts with "$ broach hull" is run from the
// repository root and its output must be exactly what the document shows.
TEST_F(HullCli, DocumentedExamplesInCliMdProduceTheirShownOutput) {
  std::istringstream doc(slurp(kSource + "/docs/cli.md"));
  std::string line;
  int examples = 0;
  while (std::getline(doc, line)) {
    if (line != "```console") continue;
    std::string cmd;
    std::getline(doc, cmd);
    std::string shown;
    while (std::getline(doc, line) && line != "```") shown += line + "\n";
    if (cmd.rfind("$ broach hull", 0) != 0) continue;
    ++examples;
    const Outcome r = broach(cmd.substr(std::string("$ broach hull ").size()), kSource);
    EXPECT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
    EXPECT_EQ(r.out, shown) << cmd;
  }
  EXPECT_GE(examples, 1);
}

// ---- bad input ---------------------------------------------------------------------------

TEST_F(HullCli, MalformedCaseJsonIsRejectedWithItsLineAndNoOutputFile) {
  std::ofstream(path("bad.json")) << "{\n  \"name\": \"x\",\n  \"hull\": {\n}\n";  // unterminated
  expect_rejected(q(path("bad.json")) + " --export out.stl", "line", path("out.stl"));
}

TEST_F(HullCli, MissingFieldIsRejectedNamingItsJsonPathAndNoOutputFile) {
  const std::string c = edited_case([](json& j) { j["mass"].erase("KG_m"); });
  expect_rejected(q(c) + " --export out.vtk", "/mass/KG_m", path("out.vtk"));
}

TEST_F(HullCli, NegativeLengthIsRejectedNamingItsJsonPathAndNoOutputFile) {
  const std::string c = edited_case([](json& j) { j["hull"]["Lpp_m"] = -18.5; });
  expect_rejected(q(c) + " --export out.stl --json", "/hull/Lpp_m", path("out.stl"));
}

TEST_F(HullCli, UnknownVariantIsRejectedNamingTheOptionAndNoOutputFile) {
  expect_rejected(q(kCase) + " --variant catamaran --export out.stl", "--variant", path("out.stl"));
  const Outcome r = broach(q(kCase) + " --variant catamaran");
  EXPECT_NE(r.err.find("catamaran"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skegs+tube"), std::string::npos) << "should list the variants: " << r.err;
}

TEST_F(HullCli, PanelsAlongOutOfRangeIsRejectedAndNoOutputFile) {
  expect_rejected(q(kCase) + " --panels-along 3 --export out.stl", "--panels-along",
                  path("out.stl"));
  expect_rejected(q(kCase) + " --panels-along 2001 --export out.stl", "--panels-along",
                  path("out.stl"));
  expect_rejected(q(kCase) + " --panels-along -60 --export out.stl", "--panels-along",
                  path("out.stl"));
}

TEST_F(HullCli, UnknownExportFormatIsRejectedAndNoOutputFile) {
  expect_rejected(q(kCase) + " --export out.obj", "--export", path("out.obj"));
}

TEST_F(HullCli, MissingCaseFileIsRejectedNamingIt) {
  expect_rejected(q(path("nowhere.json")) + " --export out.stl", "nowhere.json", path("out.stl"));
}

// One facet missing: the box is open along three edges; the message names a facet.
TEST_F(HullCli, OpenStlMeshIsRejectedNamingThePanelAndNoOutputFile) {
  auto t = box_triangles(10, 4, 3, 0, -1);
  t.erase(t.begin() + 2);  // one triangle of the top
  write_ascii_stl(path("open.stl"), t);
  expect_rejected("--mesh '" + path("open.stl").string() + "' --export out.vtk", "facet",
                  path("out.vtk"));
  const Outcome r = broach("--mesh " + q(path("open.stl")));
  EXPECT_NE(r.err.find("open"), std::string::npos) << r.err;
}

// Every facet reversed: consistently oriented but inside out (negative volume).
TEST_F(HullCli, InsideOutStlMeshIsRejectedNamingThePanelAndNoOutputFile) {
  auto t = box_triangles(10, 4, 3, 0, -1);
  for (auto& f : t) std::swap(f[1], f[2]);
  write_ascii_stl(path("inside_out.stl"), t);
  expect_rejected("--mesh '" + path("inside_out.stl").string() + "' --export out.stl", "inside out",
                  path("out.stl"));
  const Outcome r = broach("--mesh " + q(path("inside_out.stl")));
  EXPECT_NE(r.err.find("facet"), std::string::npos) << r.err;
}

// One facet flipped: inconsistent orientation, named by its facet.
TEST_F(HullCli, FlippedFacetIsRejectedNamingThePanel) {
  auto t = box_triangles(10, 4, 3, 0, -1);
  std::swap(t[5][1], t[5][2]);
  write_ascii_stl(path("flipped.stl"), t);
  expect_rejected("--mesh '" + path("flipped.stl").string() + "' --export out.stl", "facet",
                  path("out.stl"));
}

// A facet with two equal corners (zero area) is degenerate.
TEST_F(HullCli, DegenerateFacetIsRejectedNamingThePanel) {
  auto t = box_triangles(10, 4, 3, 0, -1);
  t.push_back({P{0, 0, -1}, P{0, 0, -1}, P{1, 0, -1}});
  write_ascii_stl(path("degenerate.stl"), t);
  expect_rejected("--mesh '" + path("degenerate.stl").string() + "' --export out.stl", "facet 13",
                  path("out.stl"));
}

TEST_F(HullCli, UnreadableMeshFileIsRejectedNamingItsLine) {
  std::ofstream(path("junk.stl"))
      << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n";
  expect_rejected("--mesh '" + path("junk.stl").string() + "' --export out.stl", "junk.stl",
                  path("out.stl"));
}

TEST_F(HullCli, MeshAndCaseTogetherOrNeitherAreRejected) {
  write_ascii_stl(path("box.stl"), box_triangles(10, 4, 3, 0, -1));
  const Outcome both = broach(q(kCase) + " --mesh " + q(path("box.stl")));
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(both.out.empty());
  const Outcome neither = broach("");
  EXPECT_EQ(neither.exit_code, 2) << neither.err;
  const Outcome none = broach("--json");
  EXPECT_EQ(none.exit_code, 2);
}

}  // namespace
}  // namespace broach

namespace broach {
namespace {

// A variant name is part of the --variant all export file names: one with a path in it
// is refused when the case is read, named by its JSON path, and nothing is written.
TEST_F(HullCli, VariantNamedWithAPathWritesNothingOutsideTheExportFolder) {
  const std::string c = edited_case([](json& j) { j["variants"]["v/../../x"] = json::array(); });
  fs::create_directories(path("out"));
  const Outcome r =
      broach(q(c) + " --variant all --panels-along 16 --export " + q(path("out/hull.stl")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/variants/v~1..~1..~1x"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(path("out")));
  EXPECT_FALSE(fs::exists(path("x.stl")));
}

// LCG 50 m aft of the transom: float_at_rest "converges" standing on the transom (trim
// 89.7 deg, negative draft). No such rest pose is physical: exit 2 naming the key.
TEST_F(HullCli, CentreOfGravityFarAftIsRefusedNotFloatedOnItsTransom) {
  const std::string c = edited_case([](json& j) { j["mass"]["LCG_from_AP_m"] = -50.0; });
  const Outcome r = broach(q(c) + " --panels-along 16");
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("broach: error: /mass/LCG_from_AP_m: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no physical rest equilibrium"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// So heavy (3 times the craft) that the deck edge aft is under water at rest, the trim small.
TEST_F(HullCli, DisplacementThatSinksTheDeckIsRefused) {
  const std::string c = edited_case([](json& j) { j["mass"]["displacement_t"] = 120.0; });
  const Outcome r = broach(q(c) + " --panels-along 16");
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(r.err.find("/mass/displacement_t"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(HullCli, ExistingExportIsKeptWithoutForce) {
  std::ofstream(path("hull.stl")) << "mine";
  const Outcome r = broach(q(kCase) + " --panels-along 16 --export " + q(path("hull.stl")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(path("hull.stl")), "mine");
  const Outcome f = broach(q(kCase) + " --panels-along 16 --force --export " + q(path("hull.stl")));
  EXPECT_EQ(f.exit_code, 0) << f.err;
  EXPECT_GT(fs::file_size(path("hull.stl")), 1000u);
  EXPECT_FALSE(fs::exists(path("hull.stl.partial")));
}

}  // namespace
}  // namespace broach
