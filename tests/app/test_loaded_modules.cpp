// Which of io's modules (io/image_codec.h, io/module_loader.h) each command
// loads, read from the dynamic loader's own account (LD_DEBUG=files): a
// command pays only for what it uses. A PNG render with its legend loads
// libhexray_png.so (libpng, FreeType) and never libhexray_oiio.so, whose
// OpenImageIO binds some 260 libraries; resample, info and generate load
// no image module at all; only TIFF and EXR need OpenImageIO.

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include "support/run_hexray.h"

namespace hexray {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kPngModule = "libhexray_png.so";
constexpr const char* kOiioModule = "libhexray_oiio.so";

// A generated volume with a legend, so a render letters its labels.
constexpr const char* kScene = R"(
[image]
width = 64
height = 64
legend = true
legend_title = "value"

[[object]]
type = "rectilinear_volume"
source = "generate:linear"
dims = [8, 8, 8]
)";

class LoadedModules : public ::testing::Test {
protected:
    // The loader's log of `hexray ARGS` (stderr: LD_DEBUG writes there).
    std::string loader_log(const std::string& args) {
        const test::CommandResult r = folder.hexray(args, "LD_DEBUG=files");
        EXPECT_EQ(r.status, 0) << "hexray " << args << "\n" << r.err.substr(0, 2000);
        return r.err;
    }
    test::CommandFolder folder;
};

TEST_F(LoadedModules, APngRenderWithALegendLoadsOnlyThePngModule) {
    folder.write("scene.toml", kScene);
    const std::string log = loader_log("render scene.toml -o out.png --quiet");
    EXPECT_THAT(log, HasSubstr(kPngModule)) << "the check sees dlopen'ed modules";
    EXPECT_THAT(log, Not(HasSubstr(kOiioModule)));
}

TEST_F(LoadedModules, ExrAndTiffRendersLoadOpenImageIo) {
    folder.write("scene.toml", kScene);
    EXPECT_THAT(loader_log("render scene.toml -o out.exr --quiet"), HasSubstr(kOiioModule));
    EXPECT_THAT(loader_log("render scene.toml -o out.tif --quiet"), HasSubstr(kOiioModule));
}

TEST_F(LoadedModules, GridCommandsLoadNoImageModule) {
    for (const char* args : {"generate o_grid_cylinder -o g.xyz --solution g.q --dims 9,5,3", "info g.xyz g.q",
                             "resample g.xyz g.q --field density --method trilinear --dims 4x4x4 -o g.vti --quiet",
                             "splat g.xyz g.q --field density --filter gaussian --dims 4x4x4 -o s.vti --quiet"}) {
        SCOPED_TRACE(args);
        const std::string log = loader_log(args);
        EXPECT_THAT(log, Not(HasSubstr(kPngModule)));
        EXPECT_THAT(log, Not(HasSubstr(kOiioModule)));
    }
}

}  // namespace
}  // namespace hexray
