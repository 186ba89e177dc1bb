// graspsim-cli quality, run as a separate process: contacts from a JSON file, L1 and L∞, the
// cone edge count, and every kind of malformed input.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "test_files.h"
#include "test_samples.h"

#ifndef GRASPSIM_CLI_PATH
#error "GRASPSIM_CLI_PATH must name the graspsim-cli binary (set in tests/CMakeLists.txt)"
#endif

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Describe;
using testing::ExpectInputError;
using testing::RunCli;
using testing::RunCliJson;

/// Two frictionless contacts on each face of the cube [−1, 1]³, ±0.5 off the face centres
/// (cyclically): ε = 0.5 / 3 for the L1 space (derived in closed_form_quality_test.cc).
json CubeGrasp() {
  json contacts = json::array();
  for (int i = 0; i < 3; ++i)
    for (double sigma : {1.0, -1.0})
      for (double tau : {0.5, -0.5}) {
        std::vector<double> position(3, 0.0), normal(3, 0.0);
        position[i] = sigma;
        position[(i + 1) % 3] = tau;
        normal[i] = -sigma;
        contacts.push_back({{"position", position}, {"normal", normal}, {"mu", 0}});
      }
  return {{"contacts", contacts}, {"torque_origin", {0, 0, 0}}, {"max_radius", std::sqrt(3.0)}};
}

/// Three fingers 120° apart on the equator of a sphere of radius 30 (mm, say), µ = 0.5.
json ThreeFingerGrasp() {
  json contacts = json::array();
  for (int j = 0; j < 3; ++j) {
    const double phi = 2 * M_PI * j / 3;
    contacts.push_back({{"position", {30 * std::cos(phi), 30 * std::sin(phi), 0}},
                        {"normal", {-std::cos(phi), -std::sin(phi), 0}},
                        {"mu", 0.5}});
  }
  return {
      {"contacts", contacts}, {"torque_origin", {0, 0, 0}}, {"max_radius", 30}, {"cone_edges", 8}};
}

class CliQualityTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeScratchDir(); }
  std::string Write(const json& document) { return WriteText(document.dump()); }
  std::string WriteText(const std::string& text) {
    return testing::WriteTextFile(dir_ / "contacts.json", text).string();
  }
  fs::path dir_;
};

TEST_F(CliQualityTest, CubeInL1AndLinf) {
  const std::string file = Write(CubeGrasp());
  const json l1 = RunCliJson({"quality", file, "--json"});
  for (const char* key : {"file", "gws", "cone_edges", "contacts", "force_closure", "epsilon",
                          "volume", "worst_wrench", "facets", "points"})
    EXPECT_TRUE(l1.contains(key)) << "no \"" << key << "\"";
  EXPECT_EQ(l1["file"], file);
  EXPECT_EQ(l1["gws"], "L1");
  EXPECT_EQ(l1["cone_edges"], 8);
  EXPECT_EQ(l1["contacts"], 12);
  EXPECT_EQ(l1["force_closure"], true);
  EXPECT_NEAR(l1["epsilon"].get<double>(), 0.5 / 3, 2e-4);
  EXPECT_GT(l1["volume"].get<double>(), 0);
  EXPECT_EQ(l1["points"], 12);  // frictionless: one wrench per contact
  EXPECT_EQ(l1["worst_wrench"].size(), 6u);

  const json linf = RunCliJson({"quality", file, "--gws", "Linf", "--json"});
  EXPECT_EQ(linf["gws"], "Linf");
  EXPECT_EQ(linf["points"], 4096);  // 2^12: each contact contributes nothing or its wrench
  EXPECT_EQ(linf["force_closure"], true);
  EXPECT_GT(linf["epsilon"].get<double>(), l1["epsilon"].get<double>());
  EXPECT_GT(linf["volume"].get<double>(), l1["volume"].get<double>());
}

TEST_F(CliQualityTest, WithoutTheVolumeTheSearchGradesTheGrasp) {
  const std::string file = Write(CubeGrasp());
  for (const char* gws : {"L1", "Linf"}) {
    SCOPED_TRACE(gws);
    const json hull = RunCliJson({"quality", file, "--gws", gws, "--json"});
    const json fast = RunCliJson({"quality", file, "--gws", gws, "--no-volume", "--json"});
    EXPECT_EQ(hull["method"], "qhull");
    EXPECT_TRUE(hull["epsilon_upper_bound"].is_null());
    EXPECT_EQ(fast["method"], "search");
    EXPECT_TRUE(fast["volume"].is_null());
    EXPECT_EQ(fast["force_closure"], hull["force_closure"]);
    EXPECT_NEAR(fast["epsilon"].get<double>(), hull["epsilon"].get<double>(), 2e-4);
    EXPECT_GE(fast["epsilon_upper_bound"].get<double>(), fast["epsilon"].get<double>());
    EXPECT_LE(fast["epsilon_upper_bound"].get<double>() - fast["epsilon"].get<double>(), 1e-11);
  }
  // L1 of the off-centre cube: ε = s/3 exactly (closed_form_quality_test.cc).
  EXPECT_NEAR(RunCliJson({"quality", file, "--no-volume", "--json"})["epsilon"].get<double>(),
              0.5 / 3, 1e-12);
  EXPECT_NE(RunCli({"quality", file, "--no-volume"}).out.find("support points"), std::string::npos);
}

TEST_F(CliQualityTest, EdgesFromTheFileOrTheOption) {
  const std::string file = Write(ThreeFingerGrasp());
  const json from_file = RunCliJson({"quality", file, "--json"});
  EXPECT_EQ(from_file["cone_edges"], 8);
  EXPECT_EQ(from_file["points"], 24);
  EXPECT_EQ(from_file["force_closure"], true);
  // ε ≤ 3µ/√17 for this grasp (closed_form_quality_test.cc), whatever the edges.
  EXPECT_LE(from_file["epsilon"].get<double>(), 3 * 0.5 / std::sqrt(17.0) + 2e-4);
  const json six = RunCliJson({"quality", file, "--edges", "6", "--json"});
  EXPECT_EQ(six["cone_edges"], 6);
  EXPECT_EQ(six["points"], 18);
  const json linf = RunCliJson({"quality", file, "--gws", "Linf", "--edges", "4", "--json"});
  EXPECT_EQ(linf["points"], 125);
}

TEST_F(CliQualityTest, TextOutput) {
  const std::string file = Write(CubeGrasp());
  const auto run = RunCli({"quality", file});
  ASSERT_EQ(run.exit_code, 0) << Describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out.rfind(file + ": 12 contacts, L1 wrench space with 8 cone edges: force "
                                 "closure, epsilon 0.16666",
                          0),
            0u)
      << run.out;
  EXPECT_NE(run.out.find("12 points, "), std::string::npos) << run.out;
}

TEST_F(CliQualityTest, TooFewContactsAreNotForceClosure) {
  json grasp = CubeGrasp();
  grasp["contacts"].erase(grasp["contacts"].begin() + 6, grasp["contacts"].end());
  const json quality = RunCliJson({"quality", Write(grasp), "--json"});
  EXPECT_EQ(quality["force_closure"], false);
  EXPECT_EQ(quality["epsilon"], -1);
  EXPECT_EQ(quality["facets"], 0);
  json none = CubeGrasp();
  none["contacts"] = json::array();
  EXPECT_EQ(RunCliJson({"quality", Write(none), "--json"})["epsilon"], -1);
}

TEST_F(CliQualityTest, MalformedInputNamesTheFileAndTheContact) {
  const std::string missing = (dir_ / "none.json").string();
  ExpectInputError({"quality", missing}, {missing});
  ExpectInputError({"quality", WriteText("{\"contacts\": [")}, {"contacts.json", "not valid JSON"});
  ExpectInputError({"quality", WriteText("[1, 2]")}, {"contacts.json", "must hold a JSON object"});

  auto expect_error = [&](const std::function<void(json&)>& spoil,
                          const std::vector<std::string>& needles) {
    json grasp = CubeGrasp();
    spoil(grasp);
    std::vector<std::string> all = needles;
    all.push_back("contacts.json");
    ExpectInputError({"quality", Write(grasp)}, all);
  };
  expect_error([](json& g) { g.erase("contacts"); }, {"no \"contacts\""});
  expect_error([](json& g) { g["contacts"] = 3; }, {"contacts: must be an array"});
  expect_error([](json& g) { g["extra"] = 1; }, {"unknown member \"extra\""});
  expect_error([](json& g) { g["contacts"][2] = "x"; }, {"contacts[2]: must be an object"});
  expect_error([](json& g) { g["contacts"][3]["force"] = 1; },
               {"contacts[3]: unknown member \"force\""});
  expect_error([](json& g) { g["contacts"][4].erase("position"); },
               {"contacts[4]: has no \"position\""});
  expect_error(
      [](json& g) {
        g["contacts"][5]["position"] = {1, 2};
      },
      {"contacts[5].position: must be an array of 3 numbers"});
  expect_error([](json& g) { g["contacts"][6]["normal"][1] = "y"; },
               {"contacts[6].normal[1]: must be a number"});
  expect_error(
      [](json& g) {
        g["contacts"][7]["normal"] = {0, 0, 0};
      },
      {"contacts[7].normal: is zero"});
  expect_error([](json& g) { g["contacts"][8].erase("mu"); }, {"contacts[8]: has no \"mu\""});
  expect_error([](json& g) { g["contacts"][9]["mu"] = -0.5; }, {"contacts[9].mu: must be >= 0"});
  expect_error([](json& g) { g.erase("torque_origin"); }, {"no \"torque_origin\""});
  expect_error([](json& g) { g["max_radius"] = 0; }, {"max_radius: must be positive"});
  expect_error([](json& g) { g.erase("max_radius"); }, {"no \"max_radius\""});
  expect_error([](json& g) { g["cone_edges"] = 2.5; }, {"cone_edges: must be a whole number"});
  expect_error([](json& g) { g["cone_edges"] = 0; }, {"cone_edges: must be a whole number"});
}

TEST_F(CliQualityTest, TooLargeALinfSpaceIsRefused) {
  json grasp = CubeGrasp();
  for (auto& contact : grasp["contacts"]) contact["mu"] = 0.5;  // 9^12 points
  ExpectInputError({"quality", Write(grasp), "--gws", "Linf"},
                   {"L-infinity", "more than 200000 points"});
}

TEST_F(CliQualityTest, BadOptionsAreUsageErrors) {
  const std::string file = Write(CubeGrasp());
  EXPECT_EQ(RunCli({"quality", file, "--gws", "L2"}).exit_code, 2);
  EXPECT_EQ(RunCli({"quality", file, "--edges", "0"}).exit_code, 2);
  EXPECT_EQ(RunCli({"quality"}).exit_code, 2);
}

}  // namespace
}  // namespace graspsim
