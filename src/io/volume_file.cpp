#include "io/volume_file.h"

#include "core/error.h"
#include "io/volume/metaimage.h"
#include "io/volume/nrrd.h"
#include "io/volume/text_header.h"
#include "io/volume/viper.h"
#include "io/volume/vtk_legacy.h"
#include "io/volume/vtk_xml.h"

namespace hexray {

namespace {

std::string extension_of(const std::filesystem::path& path) { return to_lower(path.extension().string()); }

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : " ") + item;
    return out;
}

}  // namespace

std::vector<std::string> readable_volume_extensions() {
    return {".vti", ".vtr", ".vtk", ".nrrd", ".nhdr", ".mhd", ".mha", ".viper"};
}

std::vector<std::string> writable_volume_extensions() { return {".vti", ".vtr", ".vtk", ".nrrd", ".nhdr", ".viper"}; }

RectilinearGrid read_volume(const std::filesystem::path& path) {
    const std::string ext = extension_of(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw InputError(in_file(path), "no such file", "an existing volume file");
    }
    if (ext == ".vti" || ext == ".vtr") return read_vtk_xml(path);
    if (ext == ".vtk") return read_vtk_legacy(path);
    if (ext == ".nrrd" || ext == ".nhdr") return read_nrrd(path);
    if (ext == ".mhd" || ext == ".mha") return read_metaimage(path);
    if (ext == ".viper") return read_viper(path);
    throw InputError(in_file(path), "unknown volume extension '" + ext + "'",
                     joined(readable_volume_extensions()));
}

void write_volume(const std::filesystem::path& path, const RectilinearGrid& grid,
                  const VolumeWriteOptions& options) {
    const std::string ext = extension_of(path);
    if (ext == ".vti") return write_vtk_xml(path, grid, VtkXmlKind::ImageData, options);
    if (ext == ".vtr") return write_vtk_xml(path, grid, VtkXmlKind::RectilinearGrid, options);
    if (ext == ".vtk") return write_vtk_legacy(path, grid, options);
    if (ext == ".nrrd" || ext == ".nhdr") return write_nrrd(path, grid, options);
    if (ext == ".viper") return write_viper(path, grid, options);
    throw InputError(in_file(path), "cannot write volume extension '" + ext + "'",
                     joined(writable_volume_extensions()));
}

}  // namespace hexray
