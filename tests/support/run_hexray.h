#pragma once
// Runs the built `hexray` binary (HEXRAY_EXECUTABLE) as a user would, in a
// fresh folder per test, with stdout and stderr captured to files outside the
// folder the command works in, so a test can check that a failed command
// leaves nothing behind.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace hexray::test {

struct CommandResult {
    int status = -1;
    std::string out;
    std::string err;
};

inline std::string read_whole_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// A folder for this test: `work/`, where commands run, and `logs/`.
class CommandFolder {
public:
    CommandFolder() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = std::filesystem::path(::testing::TempDir()) /
                ("hexray_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
        std::filesystem::remove_all(root_);
        std::filesystem::create_directories(work());
        std::filesystem::create_directories(root_ / "logs");
    }

    std::filesystem::path work() const { return root_ / "work"; }

    /// Writes `bytes` to work/NAME and returns NAME (relative, as commands see it).
    std::string write(const std::string& name, const std::string& bytes) const {
        const auto path = work() / name;
        std::filesystem::create_directories(path.parent_path());
        std::ofstream out(path, std::ios::binary);
        out << bytes;
        out.close();
        EXPECT_TRUE(out) << "cannot write " << path;
        return name;
    }

    std::string read(const std::string& name) const { return read_whole_file(work() / name); }

    /// Every file and folder under work/, relative and sorted.
    std::vector<std::string> names() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(work()))
            names.push_back(std::filesystem::relative(entry.path(), work()).string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /// Runs `hexray ARGS` in work/, with `environment` ("NAME=VALUE ...")
    /// set for it alone.
    CommandResult hexray(const std::string& args, const std::string& environment = {}) const {
        const auto out = root_ / "logs" / "stdout.txt";
        const auto err = root_ / "logs" / "stderr.txt";
        const std::string command = "cd " + shell_quoted(work().string()) + " && " + environment + " " +
                                    shell_quoted(HEXRAY_EXECUTABLE) + " " + args + " >" +
                                    shell_quoted(out.string()) + " 2>" + shell_quoted(err.string()) + " </dev/null";
        const int raw = std::system(command.c_str());
        CommandResult r;
        r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
        r.out = read_whole_file(out);
        r.err = read_whole_file(err);
        return r;
    }

private:
    std::filesystem::path root_;
};

}  // namespace hexray::test
