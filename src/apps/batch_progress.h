// "batch: 120/200 grasps" on stderr while a batch runs, when stderr is a terminal; nothing when
// it is a file or a pipe, where a stream of carriage returns would only be noise.
#pragma once

#include <mutex>
#include <string>

namespace graspsim::cli {

class BatchProgress {
 public:
  explicit BatchProgress(int total);
  /// Clears the line (if one was drawn), so what follows starts on a clean line.
  ~BatchProgress();
  BatchProgress(const BatchProgress&) = delete;
  BatchProgress& operator=(const BatchProgress&) = delete;

  /// Safe to call from any thread; counts may arrive out of order and never move the line back.
  void Report(int done);

 private:
  const int total_;
  const bool enabled_;
  std::mutex mutex_;
  int shown_ = 0;
  size_t width_ = 0;  // characters of the longest line drawn, to blank it at the end
};

}  // namespace graspsim::cli
