#pragma once
// Progress of a command's output planes (`resample`, `splat`) on stderr: a
// bar on a terminal, a line every few seconds elsewhere, nothing with
// --quiet (app/progress_bar.h). Fed from worker threads once a plane: the
// bar's lock is never taken inside a plane's loop.

#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

#include "app/progress_bar.h"

namespace hexray {

class PlaneProgressBar {
public:
    PlaneProgressBar(std::string label, bool quiet) : bar_(std::move(label), ProgressBar::mode_for_stderr(quiet)) {}
    ~PlaneProgressBar() { bar_.finish(); }
    PlaneProgressBar(const PlaneProgressBar&) = delete;
    PlaneProgressBar& operator=(const PlaneProgressBar&) = delete;

    /// What the plane loops call after each plane.
    std::function<void(std::size_t, std::size_t)> callback() {
        return [this](std::size_t done, std::size_t total) {
            const std::lock_guard<std::mutex> lock(mutex_);
            bar_.update(static_cast<int>(done), static_cast<int>(total));
        };
    }

private:
    ProgressBar bar_;
    std::mutex mutex_;
};

}  // namespace hexray
