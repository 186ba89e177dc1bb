// graspsim-cli quality with soft fingers, 3-D projections and task wrench spaces, and grasp
// --soft-fingers, run as separate processes.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_json.h"
#include "test_files.h"
#include "test_samples.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Describe;
using testing::ExpectInputError;
using testing::RunCli;
using testing::RunCliJson;

/// Two fingers pinching a ball of radius 30 on the x axis, µ = 0.5, each with a torsional
/// friction limit of 1.5 (length units of the file).
json Pinch(const json& torsion = 1.5) {
  json contacts = json::array();
  for (double s : {1.0, -1.0}) {
    json contact = {{"position", {30 * s, 0, 0}}, {"normal", {-s, 0, 0}}, {"mu", 0.5}};
    if (!torsion.is_null()) contact["torsion"] = torsion;
    contacts.push_back(contact);
  }
  return {{"contacts", contacts}, {"torque_origin", {0, 0, 0}}, {"max_radius", 30}};
}

/// Three fingers 120° apart on the equator, µ = 0.5: force closure with point contacts.
json ThreeFingers() {
  json contacts = json::array();
  for (int j = 0; j < 3; ++j) {
    const double phi = 2 * M_PI * j / 3;
    contacts.push_back({{"position", {30 * std::cos(phi), 30 * std::sin(phi), 0}},
                        {"normal", {-std::cos(phi), -std::sin(phi), 0}},
                        {"mu", 0.5}});
  }
  return {{"contacts", contacts}, {"torque_origin", {0, 0, 0}}, {"max_radius", 30}};
}

class CliQualitySlicesTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeScratchDir(); }
  std::string Write(const json& document) {
    return testing::WriteTextFile(dir_ / "contacts.json", document.dump()).string();
  }
  fs::path dir_;
};

/// Every vertex of the JSON polytope is on or inside every face plane, and each face's own
/// vertices are on its plane.
void ExpectConvexPolytope(const json& projection) {
  const json& vertices = projection["vertices"];
  const json& faces = projection["faces"];
  ASSERT_GE(vertices.size(), 4u);
  ASSERT_GE(faces.size(), 4u);
  auto dot = [](const json& a, const json& b) {
    return a[0].get<double>() * b[0].get<double>() + a[1].get<double>() * b[1].get<double>() +
           a[2].get<double>() * b[2].get<double>();
  };
  for (const json& face : faces) {
    const json& n = face["normal"];
    EXPECT_NEAR(dot(n, n), 1, 1e-9);
    ASSERT_GE(face["vertices"].size(), 3u);
    const double plane = dot(n, vertices[face["vertices"][0].get<int>()]);
    for (const json& index : face["vertices"])
      EXPECT_NEAR(dot(n, vertices[index.get<int>()]), plane, 1e-9);
    for (const json& v : vertices) EXPECT_LE(dot(n, v), plane + 1e-9);
  }
}

TEST_F(CliQualitySlicesTest, ForceProjectionOfAForceClosureGrasp) {
  const std::string file = Write(ThreeFingers());
  const json quality = RunCliJson({"quality", file, "--projection", "force", "--json"});
  ASSERT_EQ(quality["force_closure"], true);
  const json& projection = quality["projection"];
  EXPECT_EQ(projection["free"], json({"fx", "fy", "fz"}));
  EXPECT_EQ(projection["fixed"], json({{"tx", 0.0}, {"ty", 0.0}, {"tz", 0.0}}));
  EXPECT_TRUE(projection["problem"].is_null());
  ExpectConvexPolytope(projection);
  // The origin (no force) is inside: every face plane has it on its inner side.
  for (const json& face : projection["faces"]) {
    const json& v = projection["vertices"][face["vertices"][0].get<int>()];
    const json& n = face["normal"];
    EXPECT_GT(n[0].get<double>() * v[0].get<double>() + n[1].get<double>() * v[1].get<double>() +
                  n[2].get<double>() * v[2].get<double>(),
              0);
  }
  // The text gives the same counts.
  const auto run = RunCli({"quality", file, "--projection", "force"});
  ASSERT_EQ(run.exit_code, 0) << Describe(run);
  const std::string expected = "projection onto fx fy fz at tx=0 ty=0 tz=0: " +
                               std::to_string(projection["vertices"].size()) + " vertices, " +
                               std::to_string(projection["faces"].size()) + " faces";
  EXPECT_NE(run.out.find(expected), std::string::npos) << run.out;
}

TEST_F(CliQualitySlicesTest, FixEqualsThePreset) {
  const std::string file = Write(Pinch());
  const json preset =
      RunCliJson({"quality", file, "--soft-fingers", "--projection", "torque", "--json"});
  const json fixed =
      RunCliJson({"quality", file, "--soft-fingers", "--fix", "fz=0,fx=0,fy=0", "--json"});
  EXPECT_EQ(preset["projection"], fixed["projection"]);
  ExpectConvexPolytope(preset["projection"]);
  // Out of reach: with Σ normal forces ≤ 1 no force along x beyond 1 exists.
  const json beyond =
      RunCliJson({"quality", file, "--soft-fingers", "--fix", "fx=1.5,fy=0,fz=0", "--json"});
  EXPECT_TRUE(beyond["projection"]["vertices"].empty());
  EXPECT_TRUE(beyond["projection"]["problem"].is_string());
}

TEST_F(CliQualitySlicesTest, SoftFingersResistTwistAboutThePinchAxis) {
  const std::string file = Write(Pinch());
  const json point = RunCliJson({"quality", file, "--json"});
  EXPECT_EQ(point["force_closure"], false);
  EXPECT_EQ(point["soft_fingers"], 0);
  const json soft = RunCliJson({"quality", file, "--soft-fingers", "--json"});
  EXPECT_EQ(soft["force_closure"], true);
  EXPECT_EQ(soft["soft_fingers"], 2);
  EXPECT_EQ(soft["points"], 40);  // 20 ellipsoid edges each
  // The twist the pinch resists is at most torsion / max radius = 1.5 / 30 (qhull merges
  // facets within 1e-4).
  EXPECT_GT(soft["epsilon"].get<double>(), 0);
  EXPECT_LE(soft["epsilon"].get<double>(), 0.05 + 2e-4);
  // A contact without torsion stays a point contact.
  const json none = RunCliJson({"quality", Write(Pinch(nullptr)), "--soft-fingers", "--json"});
  EXPECT_EQ(none["soft_fingers"], 0);
  EXPECT_EQ(none["force_closure"], false);
}

TEST_F(CliQualitySlicesTest, TaskWrenchSpaces) {
  json document = Pinch();
  // Pushing down with 0.2: the fingers' friction holds at most µ = 0.5 (Σ normal forces ≤ 1).
  document["task_wrenches"] = {{0, 0, -0.2, 0, 0, 0}};
  json matrix = json::array();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(6, 0.0);
    row[r] = 0.1;
    matrix.push_back(row);
  }
  document["task_ellipsoid"] = {{"matrix", matrix}};
  const json soft = RunCliJson({"quality", Write(document), "--soft-fingers", "--json"});
  EXPECT_NEAR(soft["task_wrenches_scale"].get<double>(), 2.5, 1e-3);
  // A ball of radius 0.1 fits ε / 0.1 times.
  EXPECT_NEAR(soft["task_ellipsoid_scale"].get<double>(), soft["epsilon"].get<double>() / 0.1,
              1e-9);
  const auto run = RunCli({"quality", Write(document), "--soft-fingers"});
  EXPECT_NE(run.out.find("task wrenches: task wrench scale 2.5"), std::string::npos) << run.out;
}

TEST_F(CliQualitySlicesTest, BadInput) {
  const std::string file = Write(Pinch());
  ExpectInputError({"quality", file, "--fix", "tx=0,ty=0"}, {"exactly 3", "not 2"});
  ExpectInputError({"quality", file, "--fix", "tx=0,ty=0,wz=0"}, {"unknown wrench coordinate"});
  ExpectInputError({"quality", file, "--fix", "tx=0,ty=0,tz=zero"}, {"not a finite number"});
  ExpectInputError({"quality", file, "--fix", "tx=0,tx=0,tz=0"}, {"fixed twice"});
  ExpectInputError({"quality", file, "--projection", "force", "--fix", "tx=0,ty=0,tz=0"},
                   {"give one of them"});
  json frictionless = Pinch();
  frictionless["contacts"][0]["mu"] = 0;
  ExpectInputError({"quality", Write(frictionless)}, {"contacts[0].torsion", "mu > 0"});
  ExpectInputError({"quality", Write(Pinch(-1))}, {"contacts[0].torsion", ">= 0"});
  json bad_task = Pinch();
  bad_task["task_wrenches"] = {{1, 2, 3}};
  ExpectInputError({"quality", Write(bad_task)}, {"task_wrenches[0]", "6 numbers"});
  json bad_ellipsoid = Pinch();
  bad_ellipsoid["task_ellipsoid"] = {{"matrix", {{1, 0}}}};
  ExpectInputError({"quality", Write(bad_ellipsoid)}, {"task_ellipsoid.matrix", "6 rows"});
}

TEST(CliGraspSoftFingers, BarrettMugWithSoftFingers) {
  const std::string world = (testing::SourceDir() / "worlds/barrett_mug.xml").string();
  const json point = RunCliJson({"grasp", world, "--approach", "250", "--json"});
  const json soft = RunCliJson({"grasp", world, "--approach", "250", "--soft-fingers", "--json"});
  EXPECT_EQ(point["soft_fingers"], false);
  EXPECT_EQ(soft["soft_fingers"], true);
  ASSERT_EQ(soft["ok"], true);
  // The same contacts, now each with 20 friction ellipsoid edges (all have µ > 0) instead of 8.
  ASSERT_EQ(soft["contacts"].size(), point["contacts"].size());
  for (const json& contact : soft["contacts"]) ASSERT_GT(contact["mu_static"].get<double>(), 0);
  EXPECT_EQ(point["quality"]["points"].get<int>(), 8 * static_cast<int>(point["contacts"].size()));
  EXPECT_EQ(soft["quality"]["points"].get<int>(), 20 * static_cast<int>(soft["contacts"].size()));
  const auto run = RunCli({"grasp", world, "--approach", "250", "--soft-fingers"});
  EXPECT_NE(run.out.find("quality (L1, soft fingers, 20 ellipsoid edges)"), std::string::npos)
      << run.out;
}

}  // namespace
}  // namespace graspsim
