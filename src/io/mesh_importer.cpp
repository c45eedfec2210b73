#include "io/mesh_importer.h"

#include <stdexcept>

#include "io/module_loader.h"

namespace hexray {
namespace {

const MeshImporter* load_importer() {
    const auto* importer =
        static_cast<const MeshImporter*>(load_module_entry("libhexray_assimp.so", "hexray_mesh_importer"));
    if (importer->abi_version != MeshImporter::kAbiVersion)
        throw std::runtime_error("libhexray_assimp.so is of another hexray version (rebuild hexray)");
    return importer;
}

}  // namespace

const MeshImporter& mesh_importer() {
    static const MeshImporter* importer = load_importer();
    return *importer;
}

}  // namespace hexray
