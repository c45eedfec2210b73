#include "io/volume/data_block.h"

#include <fstream>

#include "io/volume/encodings.h"
#include "io/volume/text_header.h"

namespace hexray {

namespace {

std::vector<float> decode_text(std::string_view stored, std::uint64_t count, const SourceLocation& where) {
    require_bytes(count, stored.size() / 2 + 1, where, std::to_string(count) + " text values");
    TextCursor cursor(stored, where.file);
    std::vector<float> values(count);
    for (std::uint64_t i = 0; i < count; ++i) {
        const std::string_view token = cursor.next_token();
        if (token.empty()) {
            throw InputError(
                where,
                "the data ends after " + std::to_string(i) + " of " + std::to_string(count) + " values",
                "one value per node");
        }
        values[i] = static_cast<float>(parse_real(token, where, "data value"));
    }
    return values;
}

}  // namespace

std::vector<float> decode_block(std::string_view stored, std::uint64_t count, ValueType type, ByteOrder order,
                                BlockEncoding encoding, const SourceLocation& where) {
    if (encoding == BlockEncoding::Text) return decode_text(stored, count, where);
    const std::uint64_t needed = count * value_size(type);
    const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(stored.data()), stored.size());
    if (encoding == BlockEncoding::Raw) {
        require_bytes(needed, bytes.size(), where,
                      "the data (" + std::to_string(count) + " " + value_type_name(type) + ")");
        return decode_as_float(bytes.first(std::size_t(needed)), type, order);
    }
    if (needed > largest_inflated_size(bytes.size())) {
        throw InputError(where,
                         std::to_string(bytes.size()) + " compressed bytes cannot hold " +
                             std::to_string(needed) + " bytes of data",
                         "a compressed block as large as the header promises");
    }
    const auto inflated = inflate_bytes(bytes, std::size_t(needed));
    if (!inflated) {
        throw InputError(
            where, "the compressed data is corrupt or does not hold " + std::to_string(needed) + " bytes",
            "a zlib or gzip stream of one value per node");
    }
    return decode_as_float(*inflated, type, order);
}

std::string read_data_file(const std::filesystem::path& path, std::int64_t offset, std::uint64_t raw_size,
                           const SourceLocation& where) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw InputError(where, "data file '" + path.string() + "' does not exist",
                         "the data file beside the header");
    }
    const std::uint64_t size = file_size_of(path);
    const std::uint64_t start = offset < 0 ? (size >= raw_size ? size - raw_size : 0) : std::uint64_t(offset);
    require_bytes(start, size, where, "the data file's skipped header");
    if (offset < 0) require_bytes(raw_size, size, where, "the data file");
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(start));
    std::string bytes(std::size_t(size - start), '\0');
    in.read(bytes.data(), std::streamsize(bytes.size()));
    if (!in) throw InputError(in_file(path), "cannot read the data file");
    return bytes;
}

}  // namespace hexray
