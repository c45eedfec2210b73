// Writes the seed corpora of the fuzz harnesses: `fuzz_seeds DIR` fills
// DIR/<harness>/ (tests/fuzz/corpus/ is its output). Each seed is a small,
// valid file in one of the layouts the readers take, written by hexray's own
// writers where it has one, and by hand (below) where it has none.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "grid/analytic_volume.h"
#include "grid/curvilinear_generators.h"
#include "io/plot3d_writer.h"
#include "io/volume_file.h"

namespace fs = std::filesystem;
using namespace hexray;

namespace {

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

void plot3d_seeds(const fs::path& dir) {
    const GeneratedCurvilinear box = make_curvilinear({"warped_box", GridDims{2, 3, 2}});
    const GeneratedCurvilinear cyl = make_curvilinear({"o_grid_cylinder", GridDims{4, 2, 2}});
    const std::span grid(&box.grid, 1);
    struct Layout {
        const char* name;
        Plot3dWriteOptions options;
    };
    const std::vector<Layout> layouts = {
        {"le_markers_f32", {}},
        {"be_markers_f64_iblank", {ByteOrder::Big, true, true, true, false, false}},
        {"le_plain_f32_multi", {ByteOrder::Little, false, false, false, true, false}},
        {"be_plain_f32_iblank_multi", {ByteOrder::Big, false, false, true, true, false}},
        {"ascii", {ByteOrder::Little, false, false, false, false, true}},
        {"ascii_iblank_multi", {ByteOrder::Little, false, false, true, true, true}},
    };
    for (const auto& l : layouts) write_plot3d_grid(dir / (std::string("grid_") + l.name + ".xyz"), grid, l.options);
    const std::span q(&*cyl.solution, 1);
    write_plot3d_solution(dir / "q_le_markers_f32.q", q, {});
    write_plot3d_solution(dir / "q_be_plain_f64_multi.q", q, {ByteOrder::Big, false, true, false, true, false});
    write_plot3d_solution(dir / "q_ascii.q", q, {ByteOrder::Little, false, false, false, false, true});
    // Function files (no writer): ni nj nk nvars, then the variables; one
    // ASCII, one binary little-endian float32 with record markers.
    write_text(dir / "function_ascii.f", "2 2 1 2\n1 2 3 4\n5 6 7 8\n");
    std::string binary;
    auto put32 = [&](std::uint32_t v) { binary.append(reinterpret_cast<const char*>(&v), 4); };
    auto putf = [&](float v) { binary.append(reinterpret_cast<const char*>(&v), 4); };
    put32(16), put32(2), put32(2), put32(1), put32(1), put32(16);
    put32(16);
    for (float v : {0.5f, 1.5f, 2.5f, 3.5f}) putf(v);
    put32(16);
    write_text(dir / "function_le_markers_f32.f", binary);
}

RectilinearGrid small_volume(bool stretched) {
    AnalyticVolumeRequest request;
    request.name = "linear";
    request.dims = GridDims{3, 2, 2};
    request.stretched = stretched;
    return make_analytic_volume(request);
}

void vtk_seeds(const fs::path& dir) {
    const RectilinearGrid grid = small_volume(false);
    const RectilinearGrid stretched = small_volume(true);
    VolumeWriteOptions ascii;
    ascii.encoding = VolumeEncoding::Ascii;
    VolumeWriteOptions appended;
    appended.encoding = VolumeEncoding::Appended;
    appended.header_type = VtkHeaderType::UInt32;
    VolumeWriteOptions zlib;
    zlib.compress = true;
    VolumeWriteOptions float64;
    float64.value_type = ValueType::Float64;
    write_volume(dir / "points_binary.vtk", grid);
    write_volume(dir / "points_ascii.vtk", grid, ascii);
    write_volume(dir / "rectilinear_binary.vtk", stretched);
    write_volume(dir / "rectilinear_ascii.vtk", stretched, ascii);
    write_volume(dir / "image_base64.vti", grid);
    write_volume(dir / "image_ascii.vti", grid, ascii);
    write_volume(dir / "image_appended.vti", grid, appended);
    write_volume(dir / "image_zlib.vti", grid, zlib);
    write_volume(dir / "rectilinear_float64.vtr", stretched, float64);
    write_volume(dir / "rectilinear_ascii.vtr", stretched, ascii);
    // Structured grids (no writer).
    write_text(dir / "structured_ascii.vtk",
               "# vtk DataFile Version 3.0\ncurvilinear\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 1\n"
               "POINTS 4 float\n0 0 0 1 0 0 0 1 0 1 1 0.5\nPOINT_DATA 4\nSCALARS value float 1\n"
               "LOOKUP_TABLE default\n1 2 3 4\n");
    write_text(dir / "structured_ascii.vts",
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
               "<StructuredGrid WholeExtent=\"0 1 0 1 0 0\">\n<Piece Extent=\"0 1 0 1 0 0\">\n"
               "<PointData Scalars=\"value\">\n<DataArray type=\"Float32\" Name=\"value\" format=\"ascii\">1 2 3 4"
               "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float32\" NumberOfComponents=\"3\" "
               "format=\"ascii\">0 0 0 1 0 0 0 1 0 1 1 0.5</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n"
               "</VTKFile>\n");
}

void nrrd_metaimage_seeds(const fs::path& dir) {
    const RectilinearGrid grid = small_volume(false);
    VolumeWriteOptions ascii;
    ascii.encoding = VolumeEncoding::Ascii;
    VolumeWriteOptions gzip;
    gzip.encoding = VolumeEncoding::Gzip;
    VolumeWriteOptions big_int16;
    big_int16.value_type = ValueType::Int16;
    big_int16.byte_order = ByteOrder::Big;
    write_volume(dir / "raw.nrrd", grid);
    write_volume(dir / "ascii.nrrd", grid, ascii);
    write_volume(dir / "gzip.nrrd", grid, gzip);
    write_volume(dir / "int16_big.nrrd", small_volume(true), big_int16);
    // Detached headers naming the harness's data.raw / data.raw.gz (no
    // writer names those), and MetaImage, which hexray only reads.
    write_text(dir / "detached_raw.nhdr",
               "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 2\nspacings: 1 0.5 2\nencoding: raw\n"
               "endian: little\nbyte skip: 16\ndata file: data.raw\n");
    write_text(dir / "detached_gzip.nhdr",
               "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 16 16 16\nspace origin: (0,0,0)\n"
               "space directions: (1,0,0) (0,1,0) (0,0,1)\nencoding: gzip\ndatafile: data.raw.gz\n");
    write_text(dir / "local.mha",
               "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 1 2\nOffset = 0 0 0\n"
               "TransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
               "\x01\x02\x03\x04\x05\x06\x07\x08");
    write_text(dir / "detached.mhd",
               "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = True\n"
               "DimSize = 4 4 2\nElementType = MET_SHORT\nHeaderSize = -1\nElementDataFile = data.raw\n");
    write_text(dir / "text.mhd",
               "ObjectType = Image\nNDims = 2\nBinaryData = False\nDimSize = 2 2\nElementType = MET_FLOAT\n"
               "ElementDataFile = LOCAL\n0.5 1 2 4\n");
}

void mesh_seeds(const fs::path& dir) {
    write_text(dir / "tetra.obj",
               "# a tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 4\n"
               "g side\nf 1 3 4\nf 2 3 4 1\n");
    write_text(dir / "quad_texture.obj", "o quad\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\n"
                                         "vt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\nl 1 3\n");
    write_text(dir / "triangle_ascii.ply",
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
               "property float nx\nproperty float ny\nproperty float nz\nelement face 2\n"
               "property list uchar int vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n"
               "0 1 0 0 0 1\n3 0 1 2\n4 0 1 2 3\n");
    std::string binary =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) binary.append(reinterpret_cast<const char*>(&v), 4);
    binary.push_back(3);
    for (std::uint32_t i : {0u, 1u, 2u}) binary.append(reinterpret_cast<const char*>(&i), 4);
    write_text(dir / "triangle_binary.ply", binary);
}

void scene_seeds(const fs::path& dir) {
    const std::string head =
        "[image]\nwidth = 64\nheight = 48\nsamples_per_pixel = 2\nbackground = [0.1, 0.1, 0.1]\nlegend = true\n"
        "legend_title = \"v\"\n\n[camera]\nprojection = \"perspective\"\neye = [0.0, 0.0, 8.0]\n"
        "look_at = [0.0, 0.0, 0.0]\nup = [0.0, 1.0, 0.0]\nfov = 30.0\n\n[render]\nopacity_threshold = 0.95\n"
        "step = 0.1\n\n";
    write_text(dir / "meshes.toml",
               head +
                   "[[light]]\ntype = \"directional\"\ndirection = [-1.0, -1.0, -1.0]\nintensity = 0.8\n\n"
                   "[[light]]\ntype = \"point\"\nposition = [0.0, 5.0, 0.0]\ncolor = [1.0, 0.9, 0.8]\n\n"
                   "[[object]]\ntype = \"mesh\"\nfile = \"mesh.obj\"\ncolor = [0.8, 0.2, 0.2]\n"
                   "transform = { scale = 2.0, rotate = { axis = [0.0, 1.0, 0.0], angle = 30.0 }, "
                   "translate = [1.0, 0.0, 0.0] }\n\n"
                   "[[object]]\ntype = \"mesh\"\nfile = \"mesh.ply\"\n\n"
                   "[[object]]\ntype = \"mesh\"\nshape = \"sphere\"\nradius = 0.5\nsegments = 8\n"
                   "transform = [ { rotate = { axis = [1, 0, 0], angle = 90 } }, { translate = [2, 0, 0] } ]\n\n"
                   "[[object]]\ntype = \"mesh\"\nshape = \"cylinder\"\nradius = 0.5\nheight = 1.0\nsegments = 6\n\n"
                   "[[object]]\ntype = \"mesh\"\nshape = \"box\"\nsize = [1, 2, 3]\n\n"
                   "[[object]]\ntype = \"mesh\"\nshape = \"plane\"\nsize = [4, 4]\n\n"
                   "[[object]]\ntype = \"mesh\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
                   "triangles = [[0, 1, 2]]\nnormals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\n");
    write_text(dir / "rectilinear.toml",
               head +
                   "[[light]]\ntype = \"ambient\"\nintensity = 0.3\n\n"
                   "[[object]]\ntype = \"rectilinear_volume\"\nfile = \"volume.vti\"\ninterpolation = \"nearest\"\n"
                   "transfer = { preset = \"paper\", range = [0.0, 1.5] }\nisosurfaces = [{ value = 1.0, "
                   "color = [1, 1, 1], opacity = 0.5 }]\nshading = true\ngradient_threshold = 0.01\n"
                   "material = { ambient = 0.3, diffuse = 0.7, specular = 0.3, shininess = 32 }\n\n"
                   "[[object]]\ntype = \"rectilinear_volume\"\nfile = \"volume.nrrd\"\nskip_empty = false\n"
                   "transfer = { points = [[0.0, 0, 0, 1, 0], [1.0, 1, 0, 0, 0.5]], opacity_unit = 0.5 }\n\n"
                   "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:marschner_lobb\"\n"
                   "dims = [8, 8, 8]\nmin = [-1, -1, -1]\nmax = [1, 1, 1]\nstretched = true\n"
                   "interpolation = \"inverse_distance\"\nstep = 0.05\n"
                   "transfer = { shells = [{ value = 0.5, width = 0.1, color = [1, 0, 0], opacity = 0.5 }] }\n\n"
                   "[[object]]\ntype = \"rectilinear_volume\"\nsource = \"generate:linear\"\ndims = [4, 4, 4]\n"
                   "transfer = { colormap = \"preset.json\", name = \"Two\", opacity = [[0, 0], [1, 1]] }\n");
    write_text(dir / "curvilinear.toml",
               "light = []\n\n" + head +
                   "[[object]]\ntype = \"curvilinear_volume\"\ngrid = \"grid.xyz\"\nsolution = \"grid.q\"\n"
                   "field = \"mach\"\n\n"
                   "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:spherical_shells\"\n"
                   "dims = [5, 6, 3]\n\n"
                   "[[object]]\ntype = \"curvilinear_volume\"\nsource = \"generate:warped_box\"\ndims = [3, 3, 3]\n"
                   "block = 0\n");
    write_text(dir / "orthographic.toml",
               "[camera]\nprojection = \"orthographic\"\nview_height = 4.0\neye = [5, 5, 5]\n\n"
               "[[object]]\ntype = \"mesh\"\nshape = \"box\"\n");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fuzz_seeds DIR\n";
        return 2;
    }
    const fs::path root = argv[1];
    const std::vector<std::pair<const char*, void (*)(const fs::path&)>> harnesses = {
        {"plot3d", plot3d_seeds}, {"vtk", vtk_seeds}, {"nrrd_metaimage", nrrd_metaimage_seeds},
        {"mesh", mesh_seeds},     {"scene", scene_seeds}};
    for (const auto& [name, write] : harnesses) {
        fs::create_directories(root / name);
        write(root / name);
    }
    return 0;
}
