// PNG files of images (8-bit RGB).
#pragma once

#include <filesystem>

#include "graspsim/render_offscreen/image.h"

namespace graspsim::render_offscreen {

/// Writes `image` to `path` atomically: a temporary file beside it, then a rename, so a reader
/// never sees half a PNG and a failure leaves no file behind. Throws InputError naming the path
/// and the reason if the image is malformed or the file cannot be written (missing folder, no
/// permission, full disk).
void WritePng(const Image& image, const std::filesystem::path& path);

/// Reads an 8-bit RGB image from any PNG (palette, grey and alpha are converted; alpha is dropped,
/// composed onto black). Throws InputError if the file cannot be read or is not a PNG.
Image ReadPng(const std::filesystem::path& path);

}  // namespace graspsim::render_offscreen
