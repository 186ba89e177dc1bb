// graspsim-cli grasp, run as a separate process: the Barrett of worlds/barrett_mug.xml closing on
// the mug (contacts, normals, friction from the materials), the options that change the world,
// GraspIt!'s planner sample, and bad input.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "test_samples.h"

#ifndef GRASPSIM_CLI_PATH
#error "GRASPSIM_CLI_PATH must name the graspsim-cli binary (set in tests/CMakeLists.txt)"
#endif

namespace graspsim {
namespace {

using nlohmann::json;
using testing::Describe;
using testing::ExpectInputError;
using testing::RunCli;
using testing::RunCliJson;

std::string BarrettMug() { return (testing::SourceDir() / "worlds/barrett_mug.xml").string(); }

double Norm(const json& v) {
  return std::sqrt(v[0].get<double>() * v[0].get<double>() +
                   v[1].get<double>() * v[1].get<double>() +
                   v[2].get<double>() * v[2].get<double>());
}

void ExpectGraspSchema(const json& grasp) {
  for (const char* key : {"file", "hand", "object", "approach_distance", "contact_threshold", "ok",
                          "error", "approach", "autograsp", "palm_pose", "dofs", "joints",
                          "contacts", "contacts_per_link", "quality", "time_ms"})
    EXPECT_TRUE(grasp.contains(key)) << "no \"" << key << "\"";
  for (const char* key : {"approach", "autograsp", "quality", "total"})
    EXPECT_TRUE(grasp["time_ms"].contains(key)) << "no time_ms." << key;
  // The quality of a successful trial: the L1 space of 8-edge cones.
  if (grasp["ok"] == true) {
    const json& quality = grasp["quality"];
    for (const char* key : {"gws", "cone_edges", "force_closure", "epsilon", "volume",
                            "worst_wrench", "facets", "points"})
      EXPECT_TRUE(quality.contains(key)) << "no quality." << key;
    EXPECT_EQ(quality["gws"], "L1");
    EXPECT_EQ(quality["cone_edges"], 8);
    EXPECT_TRUE(quality["epsilon"].is_number());
    EXPECT_TRUE(quality["volume"].is_number());
    EXPECT_EQ(quality["worst_wrench"].size(), 6u);
  } else {
    EXPECT_TRUE(grasp["quality"].is_null());
  }
  for (const auto& contact : grasp["contacts"])
    for (const char* key : {"hand_body", "chain", "link", "object_body", "position",
                            "hand_position", "normal", "distance", "mu_static", "mu_kinetic"})
      EXPECT_TRUE(contact.contains(key)) << "no contact \"" << key << "\"";
}

/// Chains (fingers) and hand bodies with at least one contact.
std::set<int> FingersTouching(const json& grasp) {
  std::set<int> chains;
  for (const auto& contact : grasp["contacts"])
    if (!contact["chain"].is_null()) chains.insert(contact["chain"].get<int>());
  return chains;
}

TEST(CliGrasp, BarrettClosesOnTheMugWithPlasticOnGlassFriction) {
  // The committed models: a plastic Barrett and a glass mug, so µs = 0.2 and µk = 0.1 (reference
  // §4's tables, plastic row, glass column).
  const json info = RunCliJson({"info", BarrettMug(), "--json"});
  for (const auto& link : info["robots"][0]["links"]) EXPECT_EQ(link["material"], "plastic");
  ASSERT_EQ(info["bodies"][0]["name"], "mug");
  EXPECT_EQ(info["bodies"][0]["material"], "glass");

  const json grasp = RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--json"});
  ExpectGraspSchema(grasp);
  EXPECT_EQ(grasp["hand"], "Barrett");
  EXPECT_EQ(grasp["object"], "mug");
  EXPECT_EQ(grasp["approach_distance"], 0.25);
  EXPECT_EQ(grasp["contact_threshold"], 1e-4);
  EXPECT_EQ(grasp["ok"], true);
  EXPECT_TRUE(grasp["error"].is_null());
  EXPECT_EQ(grasp["approach"], "contact");
  EXPECT_EQ(grasp["autograsp"], "contact");
  EXPECT_EQ(grasp["dofs"].size(), 4u);
  EXPECT_EQ(grasp["joints"].size(), 3u);

  EXPECT_GE(grasp["contacts_per_link"].size(), 2u) << grasp["contacts_per_link"];
  EXPECT_GE(FingersTouching(grasp).size(), 2u);
  int counted = 0;
  for (const auto& [name, count] : grasp["contacts_per_link"].items()) counted += count.get<int>();
  EXPECT_EQ(counted, static_cast<int>(grasp["contacts"].size()));

  // Every contact is on the mug's surface: within its largest radius of its centre of mass.
  const json& mug = info["bodies"][0];
  const double reach = mug["max_radius"].get<double>() + 1e-3;
  for (const auto& contact : grasp["contacts"]) {
    EXPECT_EQ(contact["object_body"], "mug");
    EXPECT_NEAR(Norm(contact["normal"]), 1.0, 1e-9);
    json offset = json::array();
    for (int i = 0; i < 3; ++i)
      offset.push_back(contact["position"][i].get<double>() -
                       mug["center_of_mass"][i].get<double>());
    EXPECT_LT(Norm(offset), reach) << contact;
    EXPECT_GT(contact["distance"].get<double>(), 0);
    EXPECT_LE(contact["distance"].get<double>(), 1e-4);
    EXPECT_DOUBLE_EQ(contact["mu_static"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(contact["mu_kinetic"].get<double>(), 0.1);
  }
  // The approach moved the palm toward the mug (the hand starts 74 mm from it along -y).
  const double y = grasp["palm_pose"]["position"][1].get<double>();
  EXPECT_GT(y, -0.074);
  EXPECT_LT(y, 0);
}

TEST(CliGrasp, MaterialOptionMakesTheWholeHandRubber) {
  const json grasp =
      RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--material", "rubber", "--json"});
  ASSERT_EQ(grasp["ok"], true) << grasp["error"];
  ASSERT_FALSE(grasp["contacts"].empty());
  for (const auto& contact : grasp["contacts"]) {
    // Rubber on glass: µs = 1.0, µk = 0.9 (reference §4).
    EXPECT_DOUBLE_EQ(contact["mu_static"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(contact["mu_kinetic"].get<double>(), 0.9);
  }
}

TEST(CliGrasp, ContactThresholdOptionIsInMillimetres) {
  const json grasp = RunCliJson({"grasp", BarrettMug(), "--contact-threshold", "0.5", "--json"});
  EXPECT_DOUBLE_EQ(grasp["contact_threshold"].get<double>(), 5e-4);
  ASSERT_EQ(grasp["ok"], true) << grasp["error"];
  for (const auto& contact : grasp["contacts"]) EXPECT_LE(contact["distance"].get<double>(), 5e-4);
  // No approach asked for: the stage did not run.
  EXPECT_TRUE(grasp["approach"].is_null());
  EXPECT_EQ(grasp["time_ms"]["approach"], 0.0);
}

TEST(CliGrasp, JsonHasNumbersForEpsilonAndVolume) {
  // The Barrett on the mug touches it 5 times with µ = 0.2: a full 6-D L1 space that does not
  // hold the origin (tests/unit/grasp/object_grasp_test.cc finds the same).
  const json grasp = RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--json"});
  ASSERT_EQ(grasp["ok"], true);
  const json& quality = grasp["quality"];
  ASSERT_TRUE(quality.is_object()) << quality;
  EXPECT_EQ(quality["force_closure"], false);
  EXPECT_EQ(quality["epsilon"].get<double>(), -1);
  EXPECT_GT(quality["volume"].get<double>(), 0);
  EXPECT_GT(quality["facets"].get<int>(), 0);
  EXPECT_EQ(quality["points"].get<size_t>(), 8 * grasp["contacts"].size());
  EXPECT_GT(grasp["time_ms"]["quality"].get<double>(), 0);
  EXPECT_GE(grasp["time_ms"]["total"].get<double>(), grasp["time_ms"]["quality"].get<double>());
}

TEST(CliGrasp, TextOutputListsEveryContact) {
  const auto run = RunCli({"grasp", BarrettMug(), "--approach", "250"});
  ASSERT_EQ(run.exit_code, 0) << Describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out.rfind(BarrettMug() + ": Barrett grasps mug: ", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("approach: contact, palm moved "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("quality (L1, 8 cone edges): not force closure, volume "),
            std::string::npos)
      << run.out;

  const json grasp = RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--json"});
  size_t contact_lines = 0;
  for (size_t at = run.out.find("mu 0.2 (kinetic 0.1)"); at != std::string::npos;
       at = run.out.find("mu 0.2 (kinetic 0.1)", at + 1))
    ++contact_lines;
  EXPECT_EQ(contact_lines, grasp["contacts"].size());
  EXPECT_NE(run.out.find("Barrett_chain"), std::string::npos);
  EXPECT_NE(run.out.find(") mm, normal ("), std::string::npos);
}

TEST(CliGrasp, HandOptionChoosesTheRobotByName) {
  const json grasp = RunCliJson({"grasp", BarrettMug(), "--hand", "Barrett", "--json"});
  EXPECT_EQ(grasp["hand"], "Barrett");
}

TEST(CliGrasp, SampleBarrettClosesOnThePlannerMugWithTwoFingersOrMore) {
  GRASPSIM_REQUIRE_SAMPLES(samples);
  const json grasp = RunCliJson({"grasp", (samples / "worlds/plannerMug.xml").string(), "--json"});
  ExpectGraspSchema(grasp);
  EXPECT_EQ(grasp["ok"], true) << grasp["error"];
  EXPECT_EQ(grasp["autograsp"], "contact");
  EXPECT_GE(FingersTouching(grasp).size(), 2u) << grasp["contacts_per_link"];
}

TEST(CliGrasp, BadInputExitsWithOneAndSaysWhatIsWrong) {
  const std::string world = BarrettMug();
  const std::string library = (testing::SourceDir() / "worlds/robot_library.xml").string();
  const std::string mug_alone = (testing::SourceDir() / "models/objects/mug.xml").string();
  ExpectInputError({"grasp", "no_such_world.xml"}, {"no_such_world.xml", "no such file"});
  ExpectInputError({"grasp", world, "--hand", "Shadow"},
                   {"barrett_mug.xml", "--hand", "\"Shadow\"", "hands: Barrett"});
  ExpectInputError({"grasp", library, "--hand", "XR4000"},
                   {"robot_library.xml", "--hand", "XR4000", "cannot grasp", "Barrett"});
  ExpectInputError({"grasp", world, "--material", "velvet"},
                   {"--material", "\"velvet\"", "glass", "rubber"});
  ExpectInputError({"grasp", world, "--approach", "-10"}, {"--approach", "-10"});
  ExpectInputError({"grasp", world, "--contact-threshold", "0"}, {"--contact-threshold", "> 0"});
  ExpectInputError({"grasp", world, "--contact-threshold", "-1"}, {"--contact-threshold"});
  ExpectInputError({"grasp", library}, {"robot_library.xml", "no graspable body", "floor"});
  ExpectInputError({"grasp", mug_alone}, {"mug.xml", "no hand"});
}

TEST(CliGrasp, MissingWorldIsAUsageError) {
  const auto run = RunCli({"grasp"});
  EXPECT_EQ(run.exit_code, 2) << Describe(run);
  EXPECT_EQ(run.out, "");
}

}  // namespace
}  // namespace graspsim
