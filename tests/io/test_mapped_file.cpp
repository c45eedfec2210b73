// io/mapped_file: an input file's bytes, mapped rather than copied.

#include <gtest/gtest.h>

#include <string>

#include "io/mapped_file.h"
#include "io/volume/text_header.h"
#include "io/volume/volume_test_support.h"

namespace hexray {
namespace {

using testing::expect_input_error;
using testing::temp_path;
using testing::write_text;

TEST(MappedFile, HoldsTheBytesReadFileBytesReads) {
    const auto path = temp_path("mapped.bin");
    std::string bytes;
    for (int i = 0; i < 20000; ++i) bytes.push_back(static_cast<char>(i * 7 % 256));  // NULs included, 5 pages
    write_text(path, bytes);
    const MappedFile file(path);
#if defined(__linux__)
    EXPECT_TRUE(file.mapped());
#endif
    EXPECT_EQ(file.bytes(), read_file_bytes(path));
    EXPECT_EQ(file.bytes().size(), 20000U);
}

TEST(MappedFile, AnEmptyFileIsReadNotMapped) {
    const auto path = temp_path("empty.bin");
    write_text(path, "");
    const MappedFile file(path);
    EXPECT_FALSE(file.mapped());  // mmap refuses a length of 0
    EXPECT_TRUE(file.bytes().empty());
}

TEST(MappedFile, AMissingFileIsAnInputError) {
    expect_input_error([] { MappedFile file(temp_path("no_such_file.bin")); },
                       {"no_such_file.bin", "cannot read the file"});
}

}  // namespace
}  // namespace hexray
