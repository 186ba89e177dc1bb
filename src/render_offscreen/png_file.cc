#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "graspsim/common/error.h"
#include "graspsim/render_offscreen/png_file.h"

namespace graspsim::render_offscreen {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& problem) {
  throw InputError(InputLocation{path.string(), 0, ""}, problem);
}

// Beside the target, so the rename stays within one file system; pid and a counter keep
// concurrent writers of the same path apart.
std::filesystem::path TemporaryPathFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  return temporary;
}

}  // namespace

void WritePng(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    Fail(path, "cannot write a PNG of a " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " image holding " +
                   std::to_string(image.rgb.size()) + " bytes");
  }
  const std::filesystem::path temporary = TemporaryPathFor(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) Fail(path, std::string("cannot create the PNG file: ") + std::strerror(errno));

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const bool encoded =
      png_image_write_to_stdio(&png, file, 0, image.rgb.data(), 3 * image.width, nullptr) != 0;
  const std::string encode_problem = encoded ? "" : png.message;
  png_image_free(&png);
  // Errors of buffered writes (a full disk) show only at the flush.
  const bool flushed = std::fflush(file) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !flushed || !closed) {
    std::remove(temporary.c_str());
    Fail(path, "cannot write the PNG file: " +
                   (!encoded ? encode_problem : std::string(std::strerror(flush_errno))));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary.c_str());
    Fail(path, std::string("cannot move the PNG into place: ") + std::strerror(rename_errno));
  }
}

Image ReadPng(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string problem = png.message;
    png_image_free(&png);
    Fail(path, "cannot read the PNG file: " + problem);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  const png_color black{0, 0, 0};
  if (!png_image_finish_read(&png, &black, image.rgb.data(), 0, nullptr)) {
    const std::string problem = png.message;
    png_image_free(&png);
    Fail(path, "cannot decode the PNG file: " + problem);
  }
  return image;
}

}  // namespace graspsim::render_offscreen
