#include "io/volume/encodings.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace hexray {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64_digit(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

// Appends the bytes of one group of four characters; false if it is broken.
bool decode_group(const std::array<char, 4>& group, std::vector<std::byte>& out) {
    int padding = 0;
    std::uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) {
        if (group[i] == '=') {
            if (i < 2) return false;
            ++padding;
            bits <<= 6;
            continue;
        }
        const int digit = base64_digit(group[i]);
        if (digit < 0 || padding > 0) return false;
        bits = (bits << 6) | std::uint32_t(digit);
    }
    out.push_back(std::byte((bits >> 16) & 0xff));
    if (padding < 2) out.push_back(std::byte((bits >> 8) & 0xff));
    if (padding < 1) out.push_back(std::byte(bits & 0xff));
    return true;
}

// zlib counts in 32-bit uInt: hand it at most 1 GiB of a buffer at a time,
// the next piece only once it has used up the last.
void refill(Bytef*& next, uInt& avail, const std::byte* base, std::size_t size) {
    if (avail != 0) return;
    const std::size_t used =
        next == nullptr ? 0 : std::size_t(reinterpret_cast<const std::byte*>(next) - base);
    next = reinterpret_cast<Bytef*>(const_cast<std::byte*>(base + used));
    avail = uInt(std::min<std::size_t>(size - used, std::size_t(1) << 30));
}

}  // namespace

std::string base64_encode(std::span<const std::byte> bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t bits = std::uint32_t(bytes[i]) << 16;
        if (n > 1) bits |= std::uint32_t(bytes[i + 1]) << 8;
        if (n > 2) bits |= std::uint32_t(bytes[i + 2]);
        out += kAlphabet[(bits >> 18) & 63];
        out += kAlphabet[(bits >> 12) & 63];
        out += n > 1 ? kAlphabet[(bits >> 6) & 63] : '=';
        out += n > 2 ? kAlphabet[bits & 63] : '=';
    }
    return out;
}

std::optional<std::vector<std::byte>> base64_decode(std::string_view text) {
    std::vector<std::byte> out;
    out.reserve(text.size() / 4 * 3);
    std::array<char, 4> group{};
    int filled = 0;
    for (char c : text) {
        if (std::isspace(static_cast<unsigned char>(c))) continue;
        group[filled++] = c;
        if (filled == 4) {
            if (!decode_group(group, out)) return std::nullopt;
            filled = 0;
        }
    }
    if (filled != 0) return std::nullopt;
    return out;
}

std::vector<std::byte> compress_bytes(std::span<const std::byte> bytes, ZlibWrapper wrapper) {
    z_stream stream{};
    const int window_bits = wrapper == ZlibWrapper::Gzip ? 15 + 16 : 15;
    if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY) !=
        Z_OK) {
        throw std::runtime_error("zlib: deflateInit2 failed");
    }
    std::vector<std::byte> out(deflateBound(&stream, uLong(bytes.size())) + 64);
    int result = Z_OK;
    while (result == Z_OK) {
        refill(stream.next_in, stream.avail_in, bytes.data(), bytes.size());
        refill(stream.next_out, stream.avail_out, out.data(), out.size());
        const bool last_piece = stream.total_in + stream.avail_in == bytes.size();
        result = deflate(&stream, last_piece ? Z_FINISH : Z_NO_FLUSH);
    }
    out.resize(stream.total_out);
    deflateEnd(&stream);
    if (result != Z_STREAM_END) throw std::runtime_error("zlib: deflate did not finish");
    return out;
}

std::optional<std::vector<std::byte>> inflate_bytes(std::span<const std::byte> compressed,
                                                    std::size_t expected_size) {
    z_stream stream{};
    if (inflateInit2(&stream, 15 + 32) != Z_OK) throw std::runtime_error("zlib: inflateInit2");
    // One spare byte tells a stream that holds more than expected from one that fits.
    std::vector<std::byte> out(expected_size + 1);
    int result = Z_OK;
    while (result == Z_OK) {
        refill(stream.next_in, stream.avail_in, compressed.data(), compressed.size());
        refill(stream.next_out, stream.avail_out, out.data(), out.size());
        result = inflate(&stream, Z_NO_FLUSH);
    }
    const std::size_t produced = stream.total_out;
    inflateEnd(&stream);
    if (result != Z_STREAM_END || produced != expected_size) return std::nullopt;
    out.resize(produced);
    return out;
}

std::size_t largest_inflated_size(std::size_t compressed_size) {
    constexpr std::size_t kRatio = 1032;
    if (compressed_size > std::numeric_limits<std::size_t>::max() / kRatio - 1024) {
        return std::numeric_limits<std::size_t>::max();
    }
    return compressed_size * kRatio + 1024;
}

}  // namespace hexray
