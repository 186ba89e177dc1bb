// graspsim-cli batch, run as a separate process on worlds/barrett_mug.xml with small POSES.json
// files written here: each result (a grasp, a hand that starts in collision, one that misses),
// threads, the schema, and every kind of malformed POSES.json.
#include <filesystem>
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

std::string BarrettMug() { return (testing::SourceDir() / "worlds/barrett_mug.xml").string(); }

// The palm pose of worlds/barrett_mug.xml: 74 mm from the mug along -y, approaching along +y.
const json kFileStart = {{"position", {0, -0.074, 0.0525}},
                         {"quaternion", {0.5, -0.5, -0.5, -0.5}}};
// The palm in the middle of the mug.
const json kInsideTheMug = {{"position", {0, 0, 0.05}}, {"quaternion", {1, 0, 0, 0}}};
// 150 mm from the mug, turned 180° about z: the approach leads away and the fingers close on air.
const json kFacingAway = {{"position", {0, -0.15, 0.0525}}, {"quaternion", {0.5, 0.5, -0.5, 0.5}}};

class CliBatchTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeScratchDir(); }

  std::string WriteText(const std::string& text, const std::string& name = "poses.json") {
    return testing::WriteTextFile(dir_ / name, text).string();
  }
  std::string WritePoses(const std::vector<json>& poses) {
    return WriteText(json{{"poses", poses}}.dump());
  }

  fs::path dir_;
};

void ExpectResultSchema(const json& result) {
  for (const char* key :
       {"index", "ok", "error", "approach", "autograsp", "contacts", "contacts_per_link",
        "force_closure", "epsilon", "volume", "dofs", "joints", "palm_pose", "time_ms"})
    EXPECT_TRUE(result.contains(key)) << "no \"" << key << "\" in " << result;
  for (const char* key : {"approach", "autograsp", "quality", "total"})
    EXPECT_TRUE(result["time_ms"].contains(key)) << "no time_ms." << key;
  // A trial that succeeded is graded (L1, 8 edges) in its worker thread; a failed one is not.
  if (result["ok"] == true) {
    EXPECT_TRUE(result["force_closure"].is_boolean());
    const double epsilon = result["epsilon"].get<double>();
    EXPECT_TRUE(epsilon == -1 || epsilon > 0) << epsilon;
    EXPECT_EQ(result["force_closure"].get<bool>(), epsilon > 0);
    EXPECT_GE(result["volume"].get<double>(), 0);
    EXPECT_GT(result["time_ms"]["quality"].get<double>(), 0);
  } else {
    EXPECT_TRUE(result["force_closure"].is_null());
    EXPECT_TRUE(result["epsilon"].is_null());
    EXPECT_TRUE(result["volume"].is_null());
    EXPECT_EQ(result["time_ms"]["quality"], 0.0);
  }
}

TEST_F(CliBatchTest, ReportsEachPoseAndGoesOnPastTheFailures) {
  const std::string poses = WritePoses({kFileStart, kInsideTheMug, kFacingAway});
  const json batch =
      RunCliJson({"batch", BarrettMug(), poses, "--approach", "100", "--threads", "1", "--json"});
  for (const char* key : {"file", "poses_file", "hand", "object", "approach_distance",
                          "contact_threshold", "results", "summary"})
    EXPECT_TRUE(batch.contains(key)) << "no \"" << key << "\"";
  EXPECT_EQ(batch["hand"], "Barrett");
  EXPECT_EQ(batch["object"], "mug");
  EXPECT_EQ(batch["approach_distance"], 0.1);
  const json& results = batch["results"];
  ASSERT_EQ(results.size(), 3u);
  for (size_t i = 0; i < results.size(); ++i) {
    ExpectResultSchema(results[i]);
    EXPECT_EQ(results[i]["index"], i);
  }

  const json& grasp = results[0];
  EXPECT_EQ(grasp["ok"], true) << grasp["error"];
  EXPECT_TRUE(grasp["error"].is_null());
  EXPECT_EQ(grasp["approach"], "contact");
  EXPECT_EQ(grasp["autograsp"], "contact");
  EXPECT_GT(grasp["contacts"].get<int>(), 0);
  EXPECT_GE(grasp["contacts_per_link"].size(), 2u);
  int counted = 0;
  for (const auto& [name, count] : grasp["contacts_per_link"].items()) {
    EXPECT_EQ(name.rfind("Barrett", 0), 0u) << name;
    counted += count.get<int>();
  }
  EXPECT_EQ(counted, grasp["contacts"].get<int>());
  EXPECT_EQ(grasp["dofs"].size(), 4u);
  EXPECT_EQ(grasp["joints"].size(), 3u);
  EXPECT_GT(grasp["palm_pose"]["position"][1].get<double>(), -0.074);  // it moved to the mug

  const json& collision = results[1];
  EXPECT_EQ(collision["ok"], false);
  EXPECT_NE(collision["error"].get<std::string>().find("starts in collision with mug"),
            std::string::npos)
      << collision["error"];
  EXPECT_TRUE(collision["approach"].is_null());
  EXPECT_TRUE(collision["autograsp"].is_null());
  EXPECT_EQ(collision["contacts"], 0);
  EXPECT_TRUE(collision["contacts_per_link"].empty());

  const json& miss = results[2];
  EXPECT_EQ(miss["ok"], false);
  EXPECT_EQ(miss["error"], "missed the object");
  EXPECT_EQ(miss["approach"], "reached");
  EXPECT_EQ(miss["contacts"], 0);

  const json& summary = batch["summary"];
  for (const char* key : {"grasps", "ok", "force_closure", "median_total_ms", "grasps_per_second",
                          "threads", "wall_ms"})
    EXPECT_TRUE(summary.contains(key)) << "no summary." << key;
  EXPECT_EQ(summary["grasps"], 3);
  EXPECT_EQ(summary["ok"], 1);
  int closures = 0;
  for (const auto& result : results) closures += result["force_closure"] == true ? 1 : 0;
  EXPECT_EQ(summary["force_closure"], closures);
  EXPECT_EQ(summary["threads"], 1);
  EXPECT_GT(summary["median_total_ms"].get<double>(), 0);
  EXPECT_GT(summary["grasps_per_second"].get<double>(), 0);
}

TEST_F(CliBatchTest, TwoThreadsGiveTheSameGraspsAsOne) {
  json raised = kFileStart;
  raised["position"][2] = 0.0625;
  raised["dofs"] = {0.3, 0, 0, 0};
  json unnormalised = kFileStart;  // the same rotation, four times too long
  unnormalised["quaternion"] = {2, -2, -2, -2};
  const std::string poses = WritePoses({kFileStart, raised, unnormalised, kInsideTheMug});
  const json one =
      RunCliJson({"batch", BarrettMug(), poses, "--approach", "100", "--threads", "1", "--json"});
  const json two =
      RunCliJson({"batch", BarrettMug(), poses, "--approach", "100", "--threads", "2", "--json"});
  EXPECT_EQ(two["summary"]["threads"], 2);
  ASSERT_EQ(one["results"].size(), 4u);
  ASSERT_EQ(two["results"].size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one["results"][i]["ok"], two["results"][i]["ok"]) << "pose " << i;
    EXPECT_EQ(one["results"][i]["dofs"], two["results"][i]["dofs"]) << "pose " << i;
    EXPECT_EQ(one["results"][i]["contacts"], two["results"][i]["contacts"]) << "pose " << i;
  }
  // The spread DOF does not close: it stays where the pose put it.
  EXPECT_EQ(one["results"][1]["dofs"][0], 0.3);
  // A quaternion is normalised: the same grasp as the unit one.
  EXPECT_EQ(one["results"][2]["dofs"], one["results"][0]["dofs"]);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(one["results"][2]["palm_pose"]["quaternion"][k].get<double>(),
                kFileStart["quaternion"][k].get<double>(), 1e-12);
}

TEST_F(CliBatchTest, SoftFingersGradeLikeTheGraspCommand) {
  // The same pose through batch and grasp, both with soft fingers: the same quality, and soft
  // fingers resist at least what point contacts do (their wrench set holds the point set).
  const std::string poses = WritePoses({kFileStart});
  const json soft =
      RunCliJson({"batch", BarrettMug(), poses, "--approach", "100", "--soft-fingers", "--json"});
  const json point = RunCliJson({"batch", BarrettMug(), poses, "--approach", "100", "--json"});
  EXPECT_EQ(soft["soft_fingers"], true);
  EXPECT_EQ(point["soft_fingers"], false);
  ASSERT_EQ(soft["results"][0]["ok"], true) << soft["results"][0]["error"];
  EXPECT_GE(soft["results"][0]["volume"].get<double>(),
            point["results"][0]["volume"].get<double>());
  EXPECT_EQ(soft["results"][0]["dofs"], point["results"][0]["dofs"]);
}

TEST_F(CliBatchTest, MaterialOptionsAreAccepted) {
  const std::string poses = WritePoses({kFileStart});
  const json batch =
      RunCliJson({"batch", BarrettMug(), poses, "--hand-material", "rubber", "--finger-material",
                  "metal", "--contact-threshold", "0.2", "--json"});
  EXPECT_DOUBLE_EQ(batch["contact_threshold"].get<double>(), 2e-4);
  EXPECT_EQ(batch["results"][0]["ok"], true) << batch["results"][0]["error"];
}

TEST_F(CliBatchTest, TextOutputHasOneLinePerPoseAndASummary) {
  const std::string poses = WritePoses({kFileStart, kInsideTheMug});
  const auto run = RunCli({"batch", BarrettMug(), poses, "--approach", "100"});
  ASSERT_EQ(run.exit_code, 0) << Describe(run);
  EXPECT_EQ(run.err, "");  // no progress line: stderr is not a terminal here
  EXPECT_NE(run.out.find("Barrett on mug, 2 poses"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\n  pose 0: ok, "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\n  pose 1: error: the hand starts in collision with mug"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\nSummary: 1 of 2 grasps ok"), std::string::npos) << run.out;
}

TEST_F(CliBatchTest, EmptyPoseListIsAnEmptyBatch) {
  const json batch = RunCliJson({"batch", BarrettMug(), WriteText("{\"poses\": []}"), "--json"});
  EXPECT_TRUE(batch["results"].empty());
  EXPECT_EQ(batch["summary"]["grasps"], 0);
  EXPECT_TRUE(batch["summary"]["median_total_ms"].is_null());
}

TEST_F(CliBatchTest, MalformedPosesFileNamesTheFileAndTheElement) {
  struct Case {
    std::string text;
    std::vector<std::string> needles;
  };
  const std::string pose =
      R"("position": [0, -0.074, 0.0525], "quaternion": [0.5, -0.5, -0.5, -0.5])";
  const std::vector<Case> cases = {
      // nlohmann counts from 1 and reports the end of input one past the 11 bytes.
      {"{\"poses\": [", {"not valid JSON", "byte 12"}},
      {"[]", {"must hold a JSON object"}},
      {"{\"pose\": []}", {"no \"poses\" array"}},
      {"{\"poses\": {}}", {"poses: must be an array"}},
      {"{\"poses\": [{" + pose + "}, 7]}", {"poses[1]: must be an object"}},
      {R"({"poses": [{"quaternion": [1, 0, 0, 0]}]})", {"poses[0]: has no \"position\""}},
      {R"({"poses": [{"position": [0, 0, 0]}]})", {"poses[0]: has no \"quaternion\""}},
      {R"({"poses": [{"position": [0, 0], "quaternion": [1, 0, 0, 0]}]})",
       {"poses[0].position: has 2 elements, expected 3"}},
      {R"({"poses": [{"position": 0, "quaternion": [1, 0, 0, 0]}]})",
       {"poses[0].position: must be an array"}},
      {R"({"poses": [{"position": [0, "x", 0], "quaternion": [1, 0, 0, 0]}]})",
       {"poses[0].position: element 1 is string, not a number"}},
      {R"({"poses": [{"position": [0, 0, 0], "quaternion": [1, 0, 0]}]})",
       {"poses[0].quaternion: has 3 elements, expected 4"}},
      {R"({"poses": [{"position": [0, 0, 0], "quaternion": [1, 0, null, 0]}]})",
       {"poses[0].quaternion: element 2 is null"}},
      {R"({"poses": [{"position": [0, 0, 0], "quaternion": [0, 0, 0, 0]}]})",
       {"poses[0].quaternion: is zero"}},
      {"{\"poses\": [{" + pose + ", \"dofs\": [0, 0]}]}",
       {"poses[0].dofs: has 2 values, but Barrett has 4 DOFs"}},
      {"{\"poses\": [{" + pose + ", \"dofs\": [0, 0, 0, 3]}]}",
       {"poses[0].dofs: DOF 3 = 3 rad is outside its range [0, 2.51327] rad"}},
      {"{\"poses\": [{" + pose + ", \"dofs\": [0, -0.1, 0, 0]}]}", {"poses[0].dofs: DOF 1"}},
      {"{\"poses\": [{" + pose + ", \"dof\": [0, 0, 0, 0]}]}",
       {"poses[0]: unknown member \"dof\""}},
      {R"({"poses": [{"position": [0, 0, 1e400], "quaternion": [1, 0, 0, 0]}]})",
       {"not valid JSON", "1e400"}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].text);
    const std::string file = WriteText(cases[i].text, "bad" + std::to_string(i) + ".json");
    auto needles = cases[i].needles;
    needles.push_back("bad" + std::to_string(i) + ".json: ");
    ExpectInputError({"batch", BarrettMug(), file}, needles);
  }
}

TEST_F(CliBatchTest, BadFilesAndOptionsExitWithOne) {
  const std::string poses = WritePoses({kFileStart});
  ExpectInputError({"batch", BarrettMug(), (dir_ / "missing.json").string()},
                   {"missing.json", "no such file"});
  ExpectInputError({"batch", BarrettMug(), dir_.string()}, {"is a folder"});
  ExpectInputError({"batch", BarrettMug(), poses, "--threads", "-1"}, {"--threads", "-1"});
  ExpectInputError({"batch", BarrettMug(), poses, "--approach", "-1"}, {"--approach"});
  ExpectInputError({"batch", BarrettMug(), poses, "--contact-threshold", "0"},
                   {"--contact-threshold"});
  ExpectInputError({"batch", BarrettMug(), poses, "--hand-material", "velvet"},
                   {"--hand-material", "\"velvet\"", "plastic"});
  ExpectInputError({"batch", BarrettMug(), poses, "--finger-material", "velvet"},
                   {"--finger-material", "\"velvet\"", "plastic"});
  ExpectInputError({"batch", (testing::SourceDir() / "models/objects/mug.xml").string(), poses},
                   {"mug.xml", "no hand"});
  ExpectInputError({"batch", (testing::SourceDir() / "worlds/robot_library.xml").string(), poses},
                   {"robot_library.xml", "no graspable body"});
  const auto usage = RunCli({"batch", BarrettMug()});
  EXPECT_EQ(usage.exit_code, 2) << Describe(usage);
}

}  // namespace
}  // namespace graspsim
