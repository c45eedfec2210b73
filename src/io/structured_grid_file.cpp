#include "io/structured_grid_file.h"

#include <cctype>
#include <fstream>
#include <string>

#include "io/volume/text_header.h"
#include "io/volume/volume_arrays.h"  // kValidityArrayName
#include "io/volume/vtk_legacy.h"
#include "io/volume/vtk_xml.h"

namespace hexray {

namespace {

bool is_legacy_vtk(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string start(22, '\0');
    in.read(start.data(), std::streamsize(start.size()));
    return start == "# vtk DataFile Version";
}

CurvilinearGrid to_curvilinear(VtkDataset dataset) {
    if (!dataset.structured_grid) {
        throw InputError(dataset.where, "the file holds a rectilinear dataset, not a structured grid",
                         "DATASET STRUCTURED_GRID or a VTKFile of type StructuredGrid");
    }
    CurvilinearGrid grid(dataset.dims, std::move(dataset.points));
    for (VolumeArray& array : dataset.arrays) {
        if (grid.has_field(array.name)) {
            throw InputError(dataset.where, "two point arrays are named '" + array.name + "'",
                             "distinct array names");
        }
        // The mask the volume writers add: 0 marks an empty node.
        if (array.name == kValidityArrayName) {
            for (std::size_t n = 0; n < array.values.size(); ++n)
                if (array.values[n] == 0.0f) grid.set_valid(n, false);
            continue;
        }
        grid.add_field(std::move(array.name), std::move(array.values));
    }
    return grid;
}

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

}  // namespace

bool is_structured_grid_file(const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    if (ext == ".vts") return true;
    if (ext != ".vtk" || !is_legacy_vtk(path)) return false;
    std::ifstream in(path, std::ios::binary);
    std::string line;
    for (int n = 0; n < 4 && std::getline(in, line); ++n)  // version, title, ASCII|BINARY, DATASET
        if (lower(line).starts_with("dataset")) return lower(line).find("structured_grid") != std::string::npos;
    return false;
}

std::vector<CurvilinearGrid> read_structured_grid(const std::filesystem::path& path) {
    file_size_of(path);  // a missing file is named as such, not as a format problem
    VtkDataset dataset = is_legacy_vtk(path) ? read_vtk_legacy_dataset(path) : read_vtk_xml_dataset(path);
    std::vector<CurvilinearGrid> blocks;
    blocks.push_back(to_curvilinear(std::move(dataset)));
    return blocks;
}

}  // namespace hexray
