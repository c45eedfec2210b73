#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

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

TEST(AtomicFile, AMissingFolderIsAnInputErrorNamingIt) {
    const auto target = testing::temp_path("no_such_folder") / "deeper" / "out.txt";
    testing::expect_input_error([&] { write_file_atomically(target, [](const std::filesystem::path&) {}); },
                                {"out.txt", "does not exist"});
}

}  // namespace
}  // namespace hexray
