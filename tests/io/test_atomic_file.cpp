#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/volume/volume_test_support.h"

namespace hexray {
namespace {

std::string contents(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t files_in(const std::filesystem::path& folder) {
    return std::size_t(
        std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()));
}

TEST(AtomicFile, WritesThroughATemporaryBesideTheTarget) {
    const auto folder = testing::temp_path("atomic_ok");
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const auto target = folder / "out.txt";
    write_file_atomically(target, [&](const std::filesystem::path& tmp) {
        EXPECT_EQ(tmp.parent_path(), target.parent_path());
        EXPECT_NE(tmp, target);
        EXPECT_FALSE(std::filesystem::exists(target));
        std::ofstream(tmp) << "hello";
    });
    EXPECT_EQ(contents(target), "hello");
    EXPECT_EQ(files_in(folder), 1u);
}

TEST(AtomicFile, AFailedWriteLeavesNoFileAndKeepsTheOldOne) {
    const auto folder = testing::temp_path("atomic_fail");
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const auto target = folder / "out.txt";
    EXPECT_THROW(write_file_atomically(target,
                                       [](const std::filesystem::path& tmp) {
                                           std::ofstream(tmp) << "partial";
                                           throw std::runtime_error("disk full");
                                       }),
                 std::runtime_error);
    EXPECT_EQ(files_in(folder), 0u);
    std::ofstream(target) << "old";
    EXPECT_THROW(write_file_atomically(
                     target, [](const std::filesystem::path&) { throw std::runtime_error("disk full"); }),
                 std::runtime_error);
    EXPECT_EQ(contents(target), "old");
    EXPECT_EQ(files_in(folder), 1u);
}

TEST(AtomicFile, ReplacesAnOldFileAndLeavesNoTemporary) {
    const auto folder = testing::temp_path("atomic_replace");
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const auto target = folder / "out.txt";
    std::ofstream(target) << "old and longer";
    std::filesystem::create_hard_link(target, folder / "other_name.txt");
    write_file_atomically(target, [&](const std::filesystem::path& tmp) {
        EXPECT_EQ(contents(target), "old and longer");  // still there while the new one is written
        std::ofstream(tmp) << "new";
    });
    EXPECT_EQ(contents(target), "new");
    // The old file lives on under its other name only: replaced, not rewritten.
    EXPECT_EQ(contents(folder / "other_name.txt"), "old and longer");
    EXPECT_EQ(files_in(folder), 2u);
    // A folder in the target's place is not swapped away: an error, as before.
    const auto taken = folder / "taken";
    std::filesystem::create_directories(taken / "inside");
    EXPECT_THROW(write_file_atomically(taken, [](const std::filesystem::path& tmp) { std::ofstream(tmp) << "x"; }),
                 InputError);
    EXPECT_TRUE(std::filesystem::is_directory(taken / "inside"));
    EXPECT_EQ(files_in(folder), 3u);
}

TEST(AtomicFile, AMissingFolderIsAnInputErrorNamingIt) {
    const auto target = testing::temp_path("no_such_folder") / "deeper" / "out.txt";
    testing::expect_input_error([&] { write_file_atomically(target, [](const std::filesystem::path&) {}); },
                                {"out.txt", "does not exist"});
}

}  // namespace
}  // namespace hexray
