// Runs graspsim-cli and reads its --json stdout (integration tests of the JSON outputs).
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace graspsim::testing {

/// Runs graspsim-cli with `args`, expects exit 0, an empty stderr and exactly one JSON object on
/// stdout, and returns it (an empty object after a failure has been recorded).
inline nlohmann::json RunCliJson(const std::vector<std::string>& args) {
  const RunResult run = RunCli(args);
  EXPECT_EQ(run.exit_code, 0) << Describe(run);
  EXPECT_EQ(run.err, "");
  try {
    nlohmann::json document = nlohmann::json::parse(run.out);  // strict: nothing after the object
    EXPECT_TRUE(document.is_object()) << run.out;
    return document;
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON value: " << e.what() << "\n" << Describe(run);
    return nlohmann::json::object();
  }
}

/// Expects bad input: exit 1, nothing on stdout, and one "graspsim-cli: error: " line on stderr
/// holding every one of `needles`.
inline void ExpectInputError(const std::vector<std::string>& args,
                             const std::vector<std::string>& needles) {
  const RunResult run = RunCli(args);
  EXPECT_EQ(run.exit_code, 1) << Describe(run);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("graspsim-cli: error: ", 0), 0u) << run.err;
  for (const auto& needle : needles)
    EXPECT_NE(run.err.find(needle), std::string::npos) << "no \"" << needle << "\" in " << run.err;
}

}  // namespace graspsim::testing
