#include "io/point_cloud_file.h"

#include <cctype>

#include "core/file_extension.h"
#include "core/error.h"

namespace hexray {
namespace {

}  // namespace

bool is_point_cloud_file(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".csv" || ext == ".ply";
}

SplatPoints read_point_cloud(const std::filesystem::path& path, const std::string& field) {
    const std::string ext = lower_extension(path);
    if (ext == ".csv") return read_csv_points(path, field);
    if (ext == ".ply") return read_ply_points(path, field);
    throw InputError(SourceLocation(path), "not a point cloud ('" + ext + "')", ".csv or .ply");
}

}  // namespace hexray
