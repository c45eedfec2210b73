#pragma once
// A progress bar on stderr for work that takes longer than a second. It stays
// silent when stderr is not a terminal or when asked to be quiet.

#include <chrono>
#include <string>

namespace hexray {

class ProgressBar {
public:
    ProgressBar(std::string label, bool enabled);
    ~ProgressBar();

    void update(int done, int total);
    /// Clears the bar's line, if it drew one.
    void finish();

    /// True when stderr is a terminal.
    static bool stderr_is_terminal();

private:
    using Clock = std::chrono::steady_clock;
    std::string label_;
    bool enabled_;
    bool drawn_ = false;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_draw_{};
};

}  // namespace hexray
