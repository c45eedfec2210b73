#pragma once
// Progress of long work on stderr. On a terminal: a bar redrawn in place,
// from one second in. Elsewhere (a log, a pipe, CI): a plain line every few
// seconds. Either way, once the first rows say the work will take longer than
// a minute, one line says so with the estimated time and the clock time it
// should end. Silent when asked to be quiet.

#include <chrono>
#include <cstdio>
#include <string>

namespace hexray {

class ProgressBar {
public:
    using Clock = std::chrono::steady_clock;
    enum class Mode { quiet, terminal, lines };

    /// Writes to `out` (stderr by default).
    ProgressBar(std::string label, Mode mode, std::FILE* out = stderr);
    /// The bar on a terminal, or nothing (for commands that show no lines).
    ProgressBar(std::string label, bool enabled)
        : ProgressBar(std::move(label), enabled ? Mode::terminal : Mode::quiet) {}
    ~ProgressBar();

    void update(int done, int total) { update(done, total, Clock::now()); }
    /// The same at time `now` (for tests).
    void update(int done, int total, Clock::time_point now);
    /// Clears the bar's line, if it drew one.
    void finish();

    static bool stderr_is_terminal();
    /// terminal when stderr is a terminal, else lines; quiet when `quiet`.
    static Mode mode_for_stderr(bool quiet);

    /// Seconds left from `done` of `total` in `elapsed` seconds, at the rate so far.
    static double seconds_left(int done, int total, double elapsed);
    /// The same at the rate since the first update (infinite until work is
    /// done after it): the time before the first rows (the frame's set-up,
    /// its first pass over the image's corners) says nothing of how long
    /// rows take.
    double seconds_left_at(int done, int total, Clock::time_point now) const;
    /// "42 s", "3 min 20 s", "1 h 05 min".
    static std::string duration_text(double seconds);

    static constexpr double kLongWorkSeconds = 60.0;  // a longer estimate is announced
    static constexpr double kLineEverySeconds = 5.0;  // Mode::lines

private:
    void announce_if_long(int done, int total, Clock::time_point now);
    void draw_bar(int done, int total, double left);
    void write_line(int done, int total, double left);

    std::string label_;
    Mode mode_;
    std::FILE* out_;
    bool drawn_ = false;
    bool announced_ = false;
    Clock::time_point start_ = Clock::now();
    Clock::time_point last_draw_{};
    bool updated_ = false;  // first_ holds the first update's time and work done
    Clock::time_point first_{};
    int first_done_ = 0;
};

}  // namespace hexray
