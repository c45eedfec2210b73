#pragma once
// Temporary files for tests: a fresh folder per test, and files written into it.

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace hexray::test {

/// A folder of the running test's own (made if missing, kept as it is), so
/// tests that ctest runs side by side never share a file.
inline std::filesystem::path test_folder(const std::string& prefix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                      (prefix + "_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

/// An empty folder named after the running test, under GoogleTest's TempDir.
inline std::filesystem::path fresh_test_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                      ("hexray_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// Writes `bytes` to `path` (making its folders) and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    out.close();
    EXPECT_TRUE(out) << "cannot write " << path;
    return path;
}

}  // namespace hexray::test
