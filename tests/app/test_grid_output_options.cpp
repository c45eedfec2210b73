// What `resample` and `splat` share about their outputs
// (src/app/grid_output_options.h, src/app/plane_progress_bar.h): how each
// format is written, which formats stream their planes, and progress that
// stays silent with --quiet.

#include <thread>
#include <vector>

#include "app/grid_output_options.h"
#include "app/plane_progress_bar.h"
#include "gtest/gtest.h"

namespace hexray {
namespace {

TEST(GridOutputOptions, VtkXmlStreamsRawAppendedPlanesAndEveryFormatWritesValid) {
    for (const char* name : {"a.vti", "b.VTR"}) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(streams_planes(name));
        EXPECT_EQ(grid_write_options(name).encoding, VolumeEncoding::Appended);
        EXPECT_TRUE(grid_write_options(name).always_write_mask);
    }
    for (const char* name : {"c.nrrd", "d.vtk", "e.viper", "f.nhdr"}) {
        SCOPED_TRACE(name);
        EXPECT_FALSE(streams_planes(name));
        EXPECT_NE(grid_write_options(name).encoding, VolumeEncoding::Appended);
        EXPECT_TRUE(grid_write_options(name).always_write_mask);
    }
}

TEST(PlaneProgressBar, QuietWritesNothingWhateverTheThreadsReport) {
    ::testing::internal::CaptureStderr();
    {
        PlaneProgressBar bar("resampling", /*quiet=*/true);
        const auto report = bar.callback();
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([&] {
                for (std::size_t plane = 1; plane <= 100; ++plane) report(plane, 100);
            });
        for (std::thread& thread : threads) thread.join();
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace hexray
