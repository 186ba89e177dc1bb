#include "batch_progress.h"

#include <unistd.h>

#include <cstdio>

namespace graspsim::cli {

BatchProgress::BatchProgress(int total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

BatchProgress::~BatchProgress() {
  if (!enabled_ || width_ == 0) return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(width_), "");
  std::fflush(stderr);
}

void BatchProgress::Report(int done) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (done <= shown_) return;
  shown_ = done;
  const int written = std::fprintf(stderr, "\rbatch: %d/%d grasps", done, total_);
  if (written > 0 && static_cast<size_t>(written) > width_) width_ = static_cast<size_t>(written);
  std::fflush(stderr);
}

}  // namespace graspsim::cli
