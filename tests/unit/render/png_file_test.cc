// PNG files: a round trip is exact, and failed writes say why and leave nothing behind.
#include <unistd.h>

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "graspsim/common/error.h"
#include "graspsim/render_offscreen/offscreen_renderer.h"
#include "render_test_support.h"

namespace graspsim::render_offscreen {
namespace {

namespace fs = std::filesystem;

class PngFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");
    folder_ = fs::temp_directory_path() /
              ("graspsim_png_test_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::vector<fs::path> FolderContents() const {
    return {fs::directory_iterator(folder_), fs::directory_iterator()};
  }

  fs::path folder_;
};

TEST_F(PngFileTest, RenderedImageReadsBackIdentically) {
  scene::SceneSnapshot snapshot;
  snapshot.meshes.push_back({"sphere",
                             scene::MeshKind::kGraspable,
                             render_test::Shared(geometry::MakeSphereMesh(0.1, 24, 12)),
                             math::RigidTransform::Identity(),
                             {0.3f, 0.7f, 0.9f, 1.0f}});
  snapshot.text = {"round trip"};
  const Image image = RenderToImage(snapshot, 200, 150);
  const fs::path path = folder_ / "frame.png";
  WritePng(image, path);
  EXPECT_EQ(FolderContents(), std::vector<fs::path>{path});

  // The file is a PNG of the right size (signature, then IHDR's big-endian width and height).
  std::ifstream file(path, std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(file), {}};
  ASSERT_GT(bytes.size(), 24u);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, bytes.begin()));
  EXPECT_EQ((bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19], 200);
  EXPECT_EQ((bytes[20] << 24) | (bytes[21] << 16) | (bytes[22] << 8) | bytes[23], 150);

  const Image read = ReadPng(path);
  EXPECT_EQ(read.width, image.width);
  EXPECT_EQ(read.height, image.height);
  EXPECT_TRUE(read.rgb == image.rgb);
}

TEST_F(PngFileTest, OverwritingReplacesTheFileWhole) {
  const fs::path path = folder_ / "frame.png";
  WritePng(MakeImage(4, 3, {255, 0, 0}), path);
  WritePng(MakeImage(2, 5, {0, 0, 255}), path);
  const Image read = ReadPng(path);
  EXPECT_EQ(read.width, 2);
  EXPECT_EQ(read.height, 5);
  EXPECT_EQ(read.pixel(1, 4), (std::array<std::uint8_t, 3>{0, 0, 255}));
  EXPECT_EQ(FolderContents().size(), 1u);
}

TEST_F(PngFileTest, MissingFolderFailsWithTheReasonAndLeavesNoFile) {
  const fs::path path = folder_ / "no_such_folder" / "frame.png";
  try {
    WritePng(MakeImage(4, 4), path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(FolderContents().empty());
}

TEST_F(PngFileTest, FailedRenameRemovesTheTemporaryFile) {
  // A folder where the file should go: the temporary is written, the rename onto it fails.
  const fs::path path = folder_ / "frame.png";
  fs::create_directory(path);
  EXPECT_THROW(WritePng(MakeImage(4, 4), path), InputError);
  EXPECT_EQ(FolderContents(), std::vector<fs::path>{path});
}

TEST_F(PngFileTest, MalformedImagesAndFilesAreInputErrors) {
  Image bad = MakeImage(4, 4);
  bad.rgb.pop_back();
  EXPECT_THROW(WritePng(bad, folder_ / "bad.png"), InputError);
  EXPECT_THROW(WritePng(Image{}, folder_ / "empty.png"), InputError);
  EXPECT_TRUE(FolderContents().empty());

  std::ofstream(folder_ / "text.png") << "not a png";
  EXPECT_THROW(ReadPng(folder_ / "text.png"), InputError);
  EXPECT_THROW(ReadPng(folder_ / "missing.png"), InputError);
}

}  // namespace
}  // namespace graspsim::render_offscreen
