// Where the tests find GraspIt!'s sample files and our own test data.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace graspsim::testing {

/// GraspIt!'s sample folder: $GRASPSIM_SAMPLES, else ../shared/samples/graspit beside the source
/// tree. Empty when it does not exist (as on a user's machine).
inline std::filesystem::path SamplesDir() {
  const char* env = std::getenv("GRASPSIM_SAMPLES");
  std::filesystem::path dir = env && *env ? env : GRASPSIM_DEFAULT_SAMPLES;
  std::error_code ec;
  return std::filesystem::is_directory(dir / "models", ec) ? dir : std::filesystem::path();
}

inline std::filesystem::path SourceDir() { return GRASPSIM_SOURCE_DIR; }
inline std::filesystem::path TestDataDir() { return GRASPSIM_TEST_DATA_DIR; }

/// A fresh empty folder under the system temp dir, unique to the running test.
inline std::filesystem::path MakeScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  // The process id keeps two test runs (two checkouts, a sanitizer build) out of each other's way.
  std::string name = std::string("graspsim_") + info->test_suite_name() + "_" + info->name() + "_" +
                     std::to_string(::getpid());
  for (char& c : name)
    if (c == '/') c = '_';
  auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace graspsim::testing

/// Skips the current test, saying why, when GraspIt!'s sample files are not there.
#define GRASPSIM_REQUIRE_SAMPLES(dir_var)                                                   \
  const std::filesystem::path dir_var = ::graspsim::testing::SamplesDir();                  \
  if (dir_var.empty())                                                                      \
  GTEST_SKIP() << "GraspIt! sample files not found (set GRASPSIM_SAMPLES or place them at " \
                  "../shared/samples/graspit beside the source tree)"
