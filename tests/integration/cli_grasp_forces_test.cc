// graspsim-cli grasp --forces: the grasp force optimisation and manipulability after the
// auto-grasp, checked for equilibrium and friction from the JSON alone.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "test_samples.h"

namespace graspsim {
namespace {

using nlohmann::json;

std::string BarrettMug() { return (testing::SourceDir() / "worlds/barrett_mug.xml").string(); }

TEST(CliGraspForces, RubberBarrettHoldsTheMugsWeightInsideTheCones) {
  const json grasp = testing::RunCliJson(
      {"grasp", BarrettMug(), "--approach", "250", "--material", "rubber", "--forces", "--json"});
  ASSERT_EQ(grasp["ok"], true);
  const json& forces = grasp["forces"];
  ASSERT_TRUE(forces.is_object()) << grasp.dump();
  ASSERT_EQ(forces["status"], "optimal") << forces["message"];
  EXPECT_EQ(forces["optimal"], true);
  EXPECT_EQ(forces["cone_edges"], 8);
  EXPECT_LT(forces["residual"].get<double>(), 1e-8);
  ASSERT_EQ(forces["contacts"].size(), grasp["contacts"].size());
  EXPECT_EQ(forces["dof_torques"].size(), grasp["dofs"].size());
  EXPECT_EQ(forces["max_effort"].size(), grasp["dofs"].size());
  // The external wrench is the weight (−z, no torque); the contact forces carry it exactly.
  const json& w = forces["external_wrench"];
  EXPECT_LT(w[2].get<double>(), 0);
  double sum[3] = {0, 0, 0};
  double largest = 0;
  for (size_t i = 0; i < forces["contacts"].size(); ++i) {
    const json& f = forces["contacts"][i]["force_contact_frame"];
    const double mu = grasp["contacts"][i]["mu_static"];
    const double fz = f[2];
    EXPECT_GE(fz, -1e-9);
    EXPECT_LE(std::hypot(f[0].get<double>(), f[1].get<double>()), mu * fz + 1e-9);
    largest = std::max(largest, fz);
    for (int k = 0; k < 3; ++k) sum[k] += forces["contacts"][i]["force"][k].get<double>();
    // The world force presses into the object along its normal.
    double along_normal = 0;
    for (int k = 0; k < 3; ++k)
      along_normal += forces["contacts"][i]["force"][k].get<double>() *
                      grasp["contacts"][i]["normal"][k].get<double>();
    EXPECT_NEAR(along_normal, fz, 1e-9);
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], -w[k].get<double>(), 1e-8);
  EXPECT_NEAR(forces["max_normal_force"].get<double>(), largest, 1e-9);
  for (size_t d = 0; d < forces["dof_torques"].size(); ++d) {
    const double limit = forces["max_effort"][d];
    if (limit > 0) {
      EXPECT_LE(std::abs(forces["dof_torques"][d].get<double>()), limit + 1e-9);
    }
  }
  const json& m = forces["manipulability"];
  for (const char* key : {"index", "grasp_map_rank", "hand_jacobian_rank", "fully_actuated",
                          "compatible_dimension", "controllable_directions", "singular_values"})
    EXPECT_TRUE(m.contains(key)) << "no manipulability." << key;
  EXPECT_EQ(m["singular_values"].size(), 6u);
  EXPECT_GE(m["index"].get<double>(), 0);
}

TEST(CliGraspForces, OnlyWithTheOptionAndInTheText) {
  const json plain = testing::RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--json"});
  EXPECT_FALSE(plain.contains("forces"));
  const auto run = testing::RunCli(
      {"grasp", BarrettMug(), "--approach", "250", "--material", "rubber", "--forces"});
  ASSERT_EQ(run.exit_code, 0) << testing::Describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("grasp forces against the object's weight"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("DOF torques:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("manipulability: index"), std::string::npos) << run.out;
}

TEST(CliGraspForces, FrictionlessHandCannotHoldTheMug) {
  const json grasp = testing::RunCliJson({"grasp", BarrettMug(), "--approach", "250", "--material",
                                          "frictionless", "--forces", "--json"});
  ASSERT_EQ(grasp["ok"], true);
  EXPECT_EQ(grasp["forces"]["status"], "friction cones cannot balance the load");
  EXPECT_EQ(grasp["forces"]["optimal"], false);
  EXPECT_TRUE(grasp["forces"]["dof_torques"].is_null());
  EXPECT_NE(grasp["forces"]["message"].get<std::string>().find("friction pyramids"),
            std::string::npos);
}

}  // namespace
}  // namespace graspsim
