// Reading a case: the KNRM case parses; bad input gives every issue at once, each named
// by its JSON path (or line and column for malformed JSON).
#include "solver/case.hpp"
#include "solver/force_registry.hpp"
#include "solver/force_sections.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace broach {
namespace {

const char* kCase = BROACH_SOURCE_DIR "/cases/knrm-concept2/case.json";

nlohmann::json knrm() {
  std::ifstream in(kCase);
  return nlohmann::json::parse(in);
}

std::vector<InputIssue> issues_of(const nlohmann::json& j) {
  InputIssues issues;
  parse_case(j, issues);
  try {
    issues.throw_if_any();
  } catch (const InputError& e) {
    return e.issues();
  }
  return {};
}

bool names(const std::vector<InputIssue>& v, const std::string& where) {
  for (const auto& i : v)
    if (i.where == where) return true;
  return false;
}

std::string dump(const std::vector<InputIssue>& v) {
  std::string s;
  for (const auto& i : v) s += i.where + ": " + i.message + "\n";
  return s;
}

TEST(CaseLoad, KnrmCaseParsesWithItsFourVariants) {
  const Case c = load_case(kCase);
  EXPECT_EQ(c.name, "knrm-concept2");
  ASSERT_EQ(c.variants.size(), 4u);
  EXPECT_EQ(c.default_variant, "bare");
  EXPECT_FALSE(c.variant("bare").skegs || c.variant("bare").tube);
  EXPECT_TRUE(c.variant("skegs+tube").skegs && c.variant("skegs+tube").tube);
  EXPECT_DOUBLE_EQ(c.mass.mass_kg, 39900.0);  // displacement_t converted once
  EXPECT_DOUBLE_EQ(c.mass.G_h.x(), 6.89);
  EXPECT_EQ(c.mesh.panels_along, 60);  // the paper's converged resolution
  EXPECT_DOUBLE_EQ(c.environment.rho_kg_m3, 1025.0);
}

TEST(CaseLoad, MalformedJsonNamesLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() / "broach_case_test_malformed.json";
  {
    std::ofstream out(path);
    out << "{\n  \"name\": \"x\",\n  \"hull\": {\"Lpp_m\": 18.5,, }\n}\n";
  }
  try {
    load_case(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_NE(e.issues()[0].where.find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(e.issues()[0].message.find("malformed JSON"), std::string::npos);
  }
  std::filesystem::remove(path);
}

TEST(CaseLoad, MissingFileIsAnInputError) {
  EXPECT_THROW(load_case("/nonexistent/case.json"), InputError);
}

TEST(CaseParse, MissingFieldNamedByJsonPath) {
  auto j = knrm();
  j["hull"].erase("Lpp_m");
  j["mass"].erase("KG_m");
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/hull/Lpp_m")) << dump(v);
  EXPECT_TRUE(names(v, "/mass/KG_m")) << dump(v);
}

TEST(CaseParse, NegativeLengthRejectedWithItsPath) {
  auto j = knrm();
  j["hull"]["chine"]["beam_m"] = -4.0;
  j["appendages"]["skegs"]["span_m"] = -0.1;
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/hull/chine/beam_m")) << dump(v);
  EXPECT_TRUE(names(v, "/appendages/skegs/span_m")) << dump(v);
}

// "force_models" names registry entries: an unknown name, a repeat or a non-string is
// refused at load with its index, and the friction of "resistance" needs the wetted
// surface that "froude_krylov" measures.
TEST(CaseParse, ForceModelListNamesKnownModelsOnceEach) {
  auto j = knrm();
  j["force_models"] = {"froude_krylov", "waterjet", "froude_krylov", "froude_krylv", 3};
  auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/force_models/2")) << dump(v);  // listed twice
  EXPECT_TRUE(names(v, "/force_models/3")) << dump(v);  // unknown
  EXPECT_TRUE(names(v, "/force_models/4")) << dump(v);  // not a name
  EXPECT_FALSE(names(v, "/force_models/0")) << dump(v);
  EXPECT_NE(dump(v).find("expected one of froude_krylov, radiation,"), std::string::npos) << dump(v);
  j["force_models"] = {"resistance", "waterjet"};
  v = issues_of(j);
  EXPECT_TRUE(names(v, "/force_models")) << dump(v);
  j["force_models"] = "froude_krylov";
  EXPECT_TRUE(names(issues_of(j), "/force_models"));
  j.erase("force_models");
  InputIssues none;
  EXPECT_EQ(force_models_of(parse_case(j, none)).models, force_model_names());
}

TEST(CaseParse, UnknownVariantAndAppendageRejected) {
  auto j = knrm();
  j["variants"]["fins"] = {"bilge_keels"};
  j["default_variant"] = "nope";
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/variants/fins/0")) << dump(v);
  EXPECT_TRUE(names(v, "/default_variant")) << dump(v);
  const Case c = load_case(kCase);
  try {
    c.variant("keel");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues()[0].where, "--variant");
    EXPECT_NE(e.issues()[0].message.find("skegs+tube"), std::string::npos);  // lists the choices
  }
}

TEST(CaseParse, CollectsEveryIssueBeforeThrowing) {
  auto j = knrm();
  j["environment"]["rho_kg_m3"] = 0;
  j["mesh"]["panels_along"] = 2;
  j["hull"]["deadrise"]["aft_deg"] = "twenty";
  j["mass"]["kxx_m"] = -1;
  const auto v = issues_of(j);
  EXPECT_GE(v.size(), 4u) << dump(v);
  EXPECT_TRUE(names(v, "/environment/rho_kg_m3"));
  EXPECT_TRUE(names(v, "/mesh/panels_along"));
  EXPECT_TRUE(names(v, "/hull/deadrise/aft_deg"));
  EXPECT_TRUE(names(v, "/mass/kxx_m"));
}

TEST(CaseParse, UnknownKeysRejectedFutureSectionsKept) {
  auto j = knrm();
  j["hull"]["beam_wl_m"] = 5.0;             // not a hull parameter
  j["wavez"] = nlohmann::json::object();     // typo of a section
  j["waterjet"] = {{"count", 2}};            // a force-model section (force_sections.hpp)
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/hull/beam_wl_m")) << dump(v);
  EXPECT_TRUE(names(v, "/wavez")) << dump(v);
  EXPECT_FALSE(names(v, "/waterjet")) << dump(v);
  j["hull"].erase("beam_wl_m");
  j.erase("wavez");
  InputIssues issues;
  const Case c = parse_case(j, issues);
  EXPECT_TRUE(issues.empty());
  ASSERT_NE(c.force_models, nullptr);
  EXPECT_EQ(c.force_models->waterjet.count, 2);
}

// Geometric cross-checks: skegs outside the planar bottom, sheer below chine.
TEST(CaseParse, GeometricallyImpossibleHullOrSkegRejected) {
  auto j = knrm();
  j["appendages"]["skegs"]["root_chord_m"] = 12.0;
  auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/appendages/skegs/root_chord_m")) << dump(v);
  j = knrm();
  j["hull"]["sheer"]["height_at_transom_m"] = 1.0;
  v = issues_of(j);
  EXPECT_TRUE(names(v, "/hull")) << dump(v);
}

}  // namespace
}  // namespace broach

namespace broach {
namespace {

std::vector<InputIssue> load_issues(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("broach_case_test_" + name + ".json");
  std::ofstream(path) << text;
  try {
    load_case(path);
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    return e.issues();
  }
  std::filesystem::remove(path);
  return {};
}

// Variant names become parts of file names (hull --export, maps): a name with a slash or
// a leading dot is refused at load, named by its JSON path, for every command alike.
TEST(CaseParse, VariantNameThatIsAPathIsRefusedAtLoad) {
  auto j = knrm();
  j["variants"]["v/../../x"] = nlohmann::json::array();
  j["variants"][".hidden"] = nlohmann::json::array();
  j["variants"]["all"] = nlohmann::json::array();
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/variants/v~1..~1..~1x")) << dump(v);
  EXPECT_TRUE(names(v, "/variants/.hidden")) << dump(v);
  EXPECT_TRUE(names(v, "/variants/all")) << dump(v);
  EXPECT_EQ(v.size(), 3u) << dump(v);
  EXPECT_TRUE(variant_name_problem("skegs+tube").empty());
  EXPECT_TRUE(variant_name_problem("hull_2.b-1").empty());
}

// 1e400 is not a double: refused with the file, line and JSON path, not nlohmann's raw text.
TEST(CaseLoad, NumberBeyondTheRangeOfADoubleNamesLineAndPath) {
  std::string text = knrm().dump(2);
  const auto at = text.find("\"KG_m\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(',', at) - at, "\"KG_m\": 1e400");
  const auto v = load_issues("overflow", text);
  ASSERT_EQ(v.size(), 1u) << dump(v);
  EXPECT_NE(v[0].where.find("line "), std::string::npos) << dump(v);
  EXPECT_NE(v[0].message.find("/mass/KG_m"), std::string::npos) << dump(v);
  EXPECT_NE(v[0].message.find("1e400"), std::string::npos) << dump(v);
}

TEST(CaseLoad, KeyGivenTwiceInOneObjectIsRefusedNamingBothLines) {
  const auto v = load_issues("duplicate",
                             "{\n  \"mass\": {\n    \"KG_m\": 1.172,\n    \"KG_m\": 9.0\n  }\n}\n");
  ASSERT_EQ(v.size(), 1u) << dump(v);
  EXPECT_NE(v[0].where.find("line 4"), std::string::npos) << dump(v);
  EXPECT_NE(v[0].message.find("line 3"), std::string::npos) << dump(v);
  EXPECT_NE(v[0].message.find("/mass/KG_m"), std::string::npos) << dump(v);
}

// A tube that runs past the stem is refused naming the key the case file has
// (/appendages/tube/fwd_end_from_AP_m), not an internal name.
TEST(CaseParse, TubePastTheStemIsNamedByTheCaseKey) {
  auto j = knrm();
  j["appendages"]["tube"]["fwd_end_from_AP_m"] = 18.0;  // 0.95 Lpp = 17.575 m
  const auto v = issues_of(j);
  EXPECT_TRUE(names(v, "/appendages/tube/fwd_end_from_AP_m")) << dump(v);
  EXPECT_EQ(v.size(), 1u) << dump(v);
}

// A typo or a bad value in a force-model section (waterjet, radiation, manoeuvring, ...)
// is refused when the case is read, every one named by its JSON path, not at every run of
// a sweep.
TEST(CaseLoad, TypoInAForceModelSectionIsRefusedAtLoadWithItsPath) {
  auto j = knrm();
  j["waterjet"]["nozzle_area_m"] = 0.06;  // for nozzle_area_m2
  j["radiation"]["model"] = "convolutoin";
  j["manoeuvring"]["crossflow_drag"]["cd"] = -1.0;
  const auto v = load_issues("force_model_typo", j.dump(2));
  EXPECT_TRUE(names(v, "/waterjet/nozzle_area_m")) << dump(v);
  EXPECT_TRUE(names(v, "/radiation/model")) << dump(v);
  EXPECT_TRUE(names(v, "/manoeuvring/crossflow_drag/cd")) << dump(v);
  EXPECT_EQ(v.size(), 3u) << dump(v);
}

}  // namespace
}  // namespace broach
