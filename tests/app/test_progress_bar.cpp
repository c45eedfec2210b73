// Progress on stderr: a line every few seconds where stderr is not a
// terminal, and one early estimate when the work will take over a minute.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "app/progress_bar.h"

namespace hexray {
namespace {

using namespace std::chrono_literals;

// Everything a bar writes to a temporary FILE*.
class Captured {
public:
    Captured() : file_(std::tmpfile()) {}
    ~Captured() { std::fclose(file_); }
    std::FILE* file() { return file_; }
    std::string text() {
        std::fflush(file_);
        std::rewind(file_);
        std::string out;
        char buffer[256];
        while (std::size_t n = std::fread(buffer, 1, sizeof buffer, file_)) out.append(buffer, n);
        return out;
    }

private:
    std::FILE* file_;
};

int count_of(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(ProgressBar, WithoutATerminalItWritesALineEveryFewSeconds) {
    Captured out;
    {
        ProgressBar bar("rendering", ProgressBar::Mode::lines, out.file());
        const auto t0 = ProgressBar::Clock::now();  // just after the bar's start
        for (int s = 0; s <= 20; ++s) bar.update(s, 40, t0 + std::chrono::seconds(s));  // 40 s of work in all
    }
    const std::string text = out.text();
    EXPECT_EQ(count_of(text, "hexray: rendering "), 4) << text;  // at 5, 10, 15 and 20 s
    EXPECT_NE(text.find("hexray: rendering 12%, about 35 s left\n"), std::string::npos) << text;
    EXPECT_EQ(text.find('\r'), std::string::npos) << "no terminal control in a log";
    EXPECT_EQ(text.find("will take"), std::string::npos) << "under a minute: no announcement";
}

TEST(ProgressBar, LongWorkIsAnnouncedOnceFromTheFirstRows) {
    Captured out;
    {
        ProgressBar bar("rendering", ProgressBar::Mode::lines, out.file());
        const auto t0 = ProgressBar::Clock::now();
        bar.update(1, 100, t0 + 1s);
        bar.update(3, 100, t0 + 3s);  // 3% in 3 s: 100 s in all
        bar.update(4, 100, t0 + 4s);
    }
    const std::string text = out.text();
    EXPECT_EQ(count_of(text, "will take"), 1) << text;
    EXPECT_NE(text.find("hexray: rendering will take about 1 min 40 s (done at about "), std::string::npos) << text;
}

// A frame's set-up (its first pass over the image's corners) comes before
// any row: 3 s before the first band of 16 rows, then 32 rows in 0.5 s. The
// rows left take about 24 s, not the 5 min the rate since the start says.
TEST(ProgressBar, TheEstimateIsTheRowsRateNotTheSetUpsTime) {
    Captured out;
    {
        ProgressBar bar("rendering", ProgressBar::Mode::lines, out.file());
        const auto t0 = ProgressBar::Clock::now();
        bar.update(16, 1600, t0 + 3s);
        bar.update(48, 1600, t0 + 3500ms);
        bar.update(400, 1600, t0 + 8500ms);
    }
    const std::string text = out.text();
    EXPECT_EQ(text.find("will take"), std::string::npos) << text;
    EXPECT_NE(text.find("hexray: rendering 25%, about 17 s left\n"), std::string::npos) << text;
}

// The first update's rows tell no rate: the line says how far, not how long.
TEST(ProgressBar, NoEstimateBeforeASecondUpdate) {
    Captured out;
    {
        ProgressBar bar("rendering", ProgressBar::Mode::lines, out.file());
        bar.update(16, 1600, ProgressBar::Clock::now() + 6s);
    }
    EXPECT_EQ(out.text(), "hexray: rendering 1%\n");
}

TEST(ProgressBar, QuietWritesNothing) {
    Captured out;
    const auto t0 = ProgressBar::Clock::now();
    {
        ProgressBar bar("rendering", ProgressBar::Mode::quiet, out.file());
        for (int s = 0; s <= 100; s += 5) bar.update(s, 1000, t0 + std::chrono::seconds(s));
    }
    EXPECT_EQ(out.text(), "");
}

TEST(ProgressBar, OnATerminalTheBarShowsTimeLeftAndIsClearedAtTheEnd) {
    Captured out;
    {
        ProgressBar bar("rendering", ProgressBar::Mode::terminal, out.file());
        const auto t0 = ProgressBar::Clock::now();
        bar.update(5, 20, t0 + 1s);
        bar.update(10, 20, t0 + 2s);
    }
    const std::string text = out.text();
    EXPECT_NE(text.find("\rrendering [####################....................]  50%, about 2 s left"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K");
}

TEST(ProgressBar, DurationsReadAsPeopleSayThem) {
    EXPECT_EQ(ProgressBar::duration_text(42.4), "42 s");
    EXPECT_EQ(ProgressBar::duration_text(200.0), "3 min 20 s");
    EXPECT_EQ(ProgressBar::duration_text(3900.0), "1 h 05 min");
    EXPECT_DOUBLE_EQ(ProgressBar::seconds_left(25, 100, 10.0), 30.0);
}

}  // namespace
}  // namespace hexray
