#include "app/progress_bar.h"

#include <cmath>
#include <ctime>

#include <unistd.h>

namespace hexray {
namespace {
constexpr double kQuietStartSeconds = 1.0;
constexpr double kRedrawEverySeconds = 0.1;
// The estimate waits for this share of the work (or this long) so the first,
// often cheap, rows do not decide alone.
constexpr double kEstimateAfterShare = 0.02;
constexpr double kEstimateAfterSeconds = 2.0;
constexpr int kBarWidth = 40;

double seconds(ProgressBar::Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// The wall-clock time `seconds` from now, as HH:MM.
std::string clock_time_in(double seconds_from_now) {
    const std::time_t at = std::time(nullptr) + static_cast<std::time_t>(std::lround(seconds_from_now));
    std::tm local{};
    localtime_r(&at, &local);
    char text[16];
    std::strftime(text, sizeof text, "%H:%M", &local);
    return text;
}

// ", about 42 s left", or nothing while there is no rate to tell it from.
std::string left_text(double left) {
    return std::isfinite(left) ? ", about " + ProgressBar::duration_text(left) + " left" : std::string();
}
}  // namespace

ProgressBar::ProgressBar(std::string label, Mode mode, std::FILE* out)
    : label_(std::move(label)), mode_(mode), out_(out) {}

ProgressBar::~ProgressBar() { finish(); }

bool ProgressBar::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar::Mode ProgressBar::mode_for_stderr(bool quiet) {
    if (quiet) return Mode::quiet;
    return stderr_is_terminal() ? Mode::terminal : Mode::lines;
}

double ProgressBar::seconds_left(int done, int total, double elapsed) {
    if (done <= 0) return INFINITY;
    return elapsed * static_cast<double>(total - done) / static_cast<double>(done);
}

std::string ProgressBar::duration_text(double s) {
    const long total = std::lround(std::max(0.0, s));
    char text[32];
    if (total < 60) std::snprintf(text, sizeof text, "%ld s", total);
    else if (total < 3600) std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
    else std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, (total % 3600) / 60);
    return text;
}

double ProgressBar::seconds_left_at(int done, int total, Clock::time_point now) const {
    if (!updated_ || done <= first_done_ || now <= first_) return INFINITY;
    return seconds_left(done - first_done_, total - first_done_, seconds(now - first_));
}

void ProgressBar::update(int done, int total, Clock::time_point now) {
    if (mode_ == Mode::quiet || total <= 0) return;
    if (!updated_) updated_ = true, first_ = now, first_done_ = done;
    const double elapsed = seconds(now - start_);
    announce_if_long(done, total, now);
    if (elapsed < kQuietStartSeconds || done >= total) return;
    const double since = seconds(now - last_draw_);
    if (mode_ == Mode::terminal) {
        if (drawn_ && since < kRedrawEverySeconds) return;
        last_draw_ = now;
        draw_bar(done, total, seconds_left_at(done, total, now));
    } else {
        if (drawn_ && since < kLineEverySeconds) return;
        if (!drawn_ && elapsed < kLineEverySeconds) return;
        last_draw_ = now;
        drawn_ = true;
        write_line(done, total, seconds_left_at(done, total, now));
    }
}

void ProgressBar::announce_if_long(int done, int total, Clock::time_point now) {
    // Wait for rows done since the first update: their rate is the estimate's.
    if (announced_ || done <= first_done_ || done >= total) return;
    const double elapsed = seconds(now - start_);
    if (static_cast<double>(done) < kEstimateAfterShare * total && elapsed < kEstimateAfterSeconds) return;
    announced_ = true;  // one estimate, from the first rows
    const double left = seconds_left_at(done, total, now);
    if (elapsed + left <= kLongWorkSeconds) return;
    if (mode_ == Mode::terminal && drawn_) std::fprintf(out_, "\r\033[K");
    std::fprintf(out_, "hexray: %s will take about %s (done at about %s)\n", label_.c_str(),
                 duration_text(elapsed + left).c_str(), clock_time_in(left).c_str());
    std::fflush(out_);
    drawn_ = false;
}

void ProgressBar::draw_bar(int done, int total, double left) {
    drawn_ = true;
    const int filled = static_cast<int>(static_cast<long long>(kBarWidth) * done / total);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarWidth, '.');
    std::fprintf(out_, "\r%s [%s] %3d%%%s\033[K", label_.c_str(), bar.c_str(), static_cast<int>(100LL * done / total),
                 left_text(left).c_str());
    std::fflush(out_);
}

void ProgressBar::write_line(int done, int total, double left) {
    std::fprintf(out_, "hexray: %s %d%%%s\n", label_.c_str(), static_cast<int>(100LL * done / total),
                 left_text(left).c_str());
    std::fflush(out_);
}

void ProgressBar::finish() {
    if (!drawn_ || mode_ != Mode::terminal) return;
    std::fprintf(out_, "\r\033[K");
    std::fflush(out_);
    drawn_ = false;
}

}  // namespace hexray
