#include "app/progress_bar.h"

#include <cstdio>

#include <unistd.h>

namespace hexray {
namespace {
constexpr auto kQuietStart = std::chrono::seconds(1);
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);
constexpr int kBarWidth = 40;
}  // namespace

ProgressBar::ProgressBar(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}

ProgressBar::~ProgressBar() { finish(); }

bool ProgressBar::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressBar::update(int done, int total) {
    if (!enabled_ || total <= 0) return;
    const auto now = Clock::now();
    if (now - start_ < kQuietStart || (drawn_ && now - last_draw_ < kRedrawEvery && done < total)) return;
    last_draw_ = now;
    drawn_ = true;
    const int filled = static_cast<int>(static_cast<long long>(kBarWidth) * done / total);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%", label_.c_str(), bar.c_str(),
                 static_cast<int>(100LL * done / total));
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace hexray
