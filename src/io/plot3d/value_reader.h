#pragma once
// A PLOT3D file as a stream of records of numbers, so that headers and blocks
// are read by one piece of code whether the file is binary or ASCII. Every
// read checks that the file still holds what is asked before allocating,
// and throws InputError at the place in the file where it falls short.

#include <cstdint>
#include <vector>

#include "core/error.h"
#include "io/plot3d/plot3d_layout.h"

namespace hexray::plot3d {

class ValueReader {
public:
    virtual ~ValueReader() = default;

    /// Starts a record that holds `shape`; binary files with record markers
    /// check the leading marker here.
    virtual void open_record(const RecordShape& shape) = 0;
    /// Ends the record (checks the trailing marker).
    virtual void close_record() = 0;

    virtual std::vector<double> read_reals(std::uint64_t count) = 0;
    virtual std::vector<float> read_floats(std::uint64_t count) = 0;
    virtual std::vector<std::int32_t> read_ints(std::uint64_t count) = 0;

    /// Whether the rest of the file can hold a record of `shape`.
    virtual bool can_hold(const RecordShape& shape) const = 0;
    /// Where the next value lies: a byte offset or a line.
    virtual SourceLocation here() const = 0;
};

}  // namespace hexray::plot3d
