#include "io/plot3d/layout_detection.h"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "io/plot3d/ascii_reader.h"
#include "io/plot3d/binary_reader.h"
#include "io/plot3d/block_headers.h"
#include "io/plot3d/saturating.h"

namespace hexray::plot3d {

namespace {

/// What trying one layout found.
struct Trial {
    Plot3dFormat format;
    bool plausible = false;      // the header made sense
    std::uint64_t expected = 0;  // bytes (binary) or numbers (ASCII) the header implies
    std::uint64_t padding = 0;   // trailing zero bytes
    std::optional<InputError> failure;
    bool marker_mismatch = false;  // failed on a record marker, so says little about the data
    bool fits() const { return plausible && !failure; }
};

template <typename T>
std::vector<T> choices(const std::optional<T>& fixed, std::initializer_list<T> preferred) {
    if (fixed) return {*fixed};
    return preferred;
}

// VTK's guess: the first word is a small count, so a zero first byte and a
// non-zero last byte mean big-endian.
ByteOrder guessed_byte_order(std::string_view bytes) {
    if (bytes.size() >= 4 && bytes[0] == 0 && bytes[3] != 0) return ByteOrder::Big;
    return ByteOrder::Little;
}

std::vector<Plot3dFormat> binary_candidates(std::string_view bytes, FileKind kind, const Plot3dOverrides& o) {
    const ByteOrder first = guessed_byte_order(bytes);
    const ByteOrder second = first == ByteOrder::Big ? ByteOrder::Little : ByteOrder::Big;
    const auto iblanks = kind == FileKind::Grid ? choices(o.iblank, {false, true}) : std::vector<bool>{false};
    std::vector<Plot3dFormat> candidates;
    for (ByteOrder order : choices(o.byte_order, {first, second}))
        for (bool markers : choices(o.record_markers, {true, false}))
            for (bool multi : choices(o.multi_block, {false, true}))
                for (Plot3dPrecision precision :
                     choices(o.precision, {Plot3dPrecision::float32, Plot3dPrecision::float64}))
                    for (bool iblank : iblanks) {
                        candidates.push_back({order, markers, precision, iblank, false, 1, multi});
                    }
    return candidates;
}

std::vector<Plot3dFormat> ascii_candidates(FileKind kind, const Plot3dOverrides& o) {
    const auto iblanks = kind == FileKind::Grid ? choices(o.iblank, {false, true}) : std::vector<bool>{false};
    std::vector<Plot3dFormat> candidates;
    for (bool multi : choices(o.multi_block, {false, true}))
        for (bool iblank : iblanks) {
            candidates.push_back(
                {ByteOrder::Little, false, Plot3dPrecision::float64, iblank, true, 1, multi});
        }
    return candidates;
}

std::string size_text(std::uint64_t size) {
    return size == kSaturated ? "more than 2^64" : std::to_string(size);
}

std::string block_label(std::size_t b, std::size_t blocks) {
    return "block " + std::to_string(b) + " of " + std::to_string(blocks);
}

// Walks the records the header promises; the walk stops, at the offset of
// the first record the file cannot hold, before anything is decoded.
void walk_binary_records(BinaryReader& in, const std::vector<BlockHeader>& headers, const Trial& trial,
                         FileKind kind) {
    for (std::size_t b = 0; b < headers.size(); ++b) {
        for (const RecordShape& record : block_records(kind, headers[b], trial.format.iblank)) {
            if (!in.can_hold(record)) {
                throw InputError(in.here(),
                                 "the header's " + dims_text(headers[b].dims) + " " +
                                     block_label(b, headers.size()) + " needs " +
                                     size_text(in.stored_size(record)) +
                                     " bytes here, more than the file holds",
                                 size_text(trial.expected) + " bytes in all");
            }
            in.skip_record(record);
        }
    }
}

std::optional<InputError> trailing_garbage(std::string_view bytes, std::uint64_t end,
                                           const std::filesystem::path& file) {
    const auto nonzero =
        std::find_if(bytes.begin() + std::ptrdiff_t(end), bytes.end(), [](char c) { return c != 0; });
    if (nonzero == bytes.end()) return std::nullopt;
    const std::uint64_t at = std::uint64_t(nonzero - bytes.begin());
    return InputError(SourceLocation::at_byte(file, at),
                      std::to_string(bytes.size() - end) + " bytes after the data, ending at byte " +
                          std::to_string(end) + ", are not zero padding",
                      "the file to end with its last block, or zero bytes");
}

Trial try_binary(std::string_view bytes, const std::filesystem::path& file, FileKind kind,
                 const Plot3dFormat& format) {
    Trial trial;
    trial.format = format;
    BinaryReader in(bytes, format, file);
    try {
        const std::vector<BlockHeader> headers = read_block_headers(in, kind, format.multi_block);
        trial.plausible = true;
        trial.format.blocks = headers.size();
        trial.expected = in.position();
        for (const BlockHeader& header : headers)
            for (const RecordShape& record : block_records(kind, header, format.iblank))
                trial.expected = saturating_add(trial.expected, in.stored_size(record));
        walk_binary_records(in, headers, trial, kind);
    } catch (const RecordMarkerError& e) {
        trial.failure = e;
        trial.marker_mismatch = true;
        return trial;
    } catch (const InputError& e) {
        trial.failure = e;
        return trial;
    }
    trial.failure = trailing_garbage(bytes, in.position(), file);
    trial.padding = bytes.size() - in.position();
    return trial;
}

Trial try_ascii(std::string_view text, const std::filesystem::path& file, FileKind kind,
                const Plot3dFormat& format) {
    Trial trial;
    trial.format = format;
    AsciiReader in(text, file);
    try {
        const std::vector<BlockHeader> headers = read_block_headers(in, kind, format.multi_block);
        trial.plausible = true;
        trial.format.blocks = headers.size();
        trial.expected = in.numbers_read();
        for (const BlockHeader& header : headers)
            for (const RecordShape& record : block_records(kind, header, format.iblank))
                trial.expected = saturating_add(trial.expected, saturating_add(record.reals, record.ints));
    } catch (const InputError& e) {
        trial.failure = e;
        return trial;
    }
    const std::uint64_t total = in.numbers_in_file();
    if (trial.expected != total) {
        const std::string found =
            trial.expected > total ? "the file ends after " + std::to_string(total) + " numbers"
                                   : std::to_string(total - trial.expected) + " numbers after the last block";
        trial.failure = InputError(at_line(file, in.last_line()), found,
                                   std::to_string(trial.expected) + " numbers, as the header says");
    }
    return trial;
}

// The message of `e` without the location it starts with.
std::string reason_of(const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = e.location().to_string() + ": ";
    return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

// Whether some layout of `kind` accounts for the whole file.
bool fits_as(std::string_view bytes, const std::filesystem::path& file, FileKind kind, bool ascii);

// The likely mistake behind a file no layout fits: another kind of PLOT3D
// file (grid and Q swapped, a function file), or a .p3d metadata file.
std::string likely_mistake(std::string_view bytes, const std::filesystem::path& file, FileKind kind, bool ascii) {
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    if (file.extension() == ".p3d" || (first != std::string_view::npos && bytes[first] == '{'))
        return "a .p3d file is JSON naming the grid and Q files; give those files instead";
    for (FileKind other : {FileKind::Grid, FileKind::Solution, FileKind::Function}) {
        if (other == kind || !fits_as(bytes, file, other, ascii)) continue;
        if (other == FileKind::Function) return "it is laid out as a PLOT3D function file, which hexray does not render";
        return "it is laid out as a PLOT3D " + std::string(kind_name(other)) +
               " file: are the grid and the Q file swapped?";
    }
    return "";
}

// One line: the most likely layout's failure and, where one can be told,
// the likely mistake; the other layouts' needs are left out (a dump of them
// helped no one).
[[noreturn]] void throw_no_layout(const std::vector<Trial>& trials, std::string_view bytes,
                                  const std::filesystem::path& file, FileKind kind, std::string_view note) {
    const bool ascii = trials.front().format.ascii;
    // The most telling failure: a layout whose header made sense, else one
    // that failed on a value rather than on a record marker.
    auto likely = std::find_if(trials.begin(), trials.end(), [](const Trial& t) { return t.plausible; });
    if (likely == trials.end())
        likely =
            std::find_if(trials.begin(), trials.end(), [](const Trial& t) { return !t.marker_mismatch; });
    const Trial& shown = likely != trials.end() ? *likely : trials.front();
    const std::string size = ascii ? "" : " " + std::to_string(bytes.size()) + "-byte";
    const std::string mistake = likely_mistake(bytes, file, kind, ascii);
    throw InputError(
        shown.failure->location(),
        "no PLOT3D " + std::string(kind_name(kind)) + " layout fits this" + size + " file" + std::string(note) +
            (mistake.empty() ? "" : ": " + mistake) + " (the likeliest layout, " + describe_layout(shown.format, kind) +
            ", fails: " + reason_of(*shown.failure) + ")",
        "a PLOT3D " + std::string(kind_name(kind)) + " file, or the layout options (byte order, record markers, "
        "precision, iblank, multi-block) that fit it");
}

// A file of printable text that is not ASCII PLOT3D (a README, a log): worth
// saying, since its bytes read as a binary header are only nonsense.
std::string prose_note(std::string_view bytes) {
    const std::string_view start = bytes.substr(0, 12);
    const bool printable = std::all_of(start.begin(), start.end(), [](char c) {
        return (c >= ' ' && c <= '~') || c == '\n' || c == '\r' || c == '\t';
    });
    if (!printable) return "";
    std::string shown(start);
    std::replace_if(
        shown.begin(), shown.end(), [](char c) { return c < ' '; }, ' ');
    return " (it begins with text, \"" + shown + "\", not a binary header)";
}

bool overrides_need_binary(const Plot3dOverrides& o) {
    return o.byte_order.has_value() || o.record_markers.has_value() || o.precision.has_value();
}

bool fits_as(std::string_view bytes, const std::filesystem::path& file, FileKind kind, bool ascii) {
    const Plot3dOverrides none;
    if (ascii) {
        for (const auto& format : ascii_candidates(kind, none))
            if (try_ascii(bytes, file, kind, format).fits()) return true;
        return false;
    }
    for (const auto& format : binary_candidates(bytes, kind, none))
        if (try_binary(bytes, file, kind, format).fits()) return true;
    return false;
}

}  // namespace

Plot3dFormat detect_layout(std::string_view bytes, const std::filesystem::path& file, FileKind kind,
                           const Plot3dOverrides& overrides) {
    if (bytes.empty()) {
        throw InputError(SourceLocation(file), "the file is empty",
                         "a PLOT3D " + std::string(kind_name(kind)) + " file");
    }
    const bool text = looks_like_text(bytes);
    const bool ascii = text && !overrides_need_binary(overrides);
    std::vector<Trial> trials;
    if (ascii) {
        for (const auto& format : ascii_candidates(kind, overrides))
            trials.push_back(try_ascii(bytes, file, kind, format));
    } else {
        for (const auto& format : binary_candidates(bytes, kind, overrides))
            trials.push_back(try_binary(bytes, file, kind, format));
    }
    // Exact fits first, then padded ones, each in the preference order.
    const Trial* best = nullptr;
    for (const Trial& trial : trials) {
        if (trial.fits() && (!best || (best->padding > 0 && trial.padding == 0))) best = &trial;
    }
    if (best) return best->format;
    // Text read as binary only because an override asked for it: say so.
    const std::string note = ascii ? ""
                             : text ? " (it begins like ASCII text, but the overrides ask for binary)"
                                    : prose_note(bytes);
    throw_no_layout(trials, bytes, file, kind, note);
}

}  // namespace hexray::plot3d
