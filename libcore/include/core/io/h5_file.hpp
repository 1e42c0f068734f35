// SPDX-License-Identifier: MIT
/// H5File: an RAII HDF5 file with attributes, time-independent datasets and extendable series.
#pragma once

#include "core/types.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace core::io {

/// Dimensions of a dataset or of one frame of a series, outermost first (C order).
/// An empty shape is a scalar.
using Shape = std::vector<Index>;

/// Element type of the `value` dataset of a series.
enum class SeriesType {
    Float64, ///< IEEE double (every physical quantity)
    Int32,   ///< 32-bit integer (periodic image counts)
};

/// A dataset read back as a flat row-major array with its shape.
template <class T>
struct Array {
    std::vector<T> values; ///< row-major (C order), product(shape) elements
    Shape shape;           ///< empty for a scalar
};

/// An H5MD time-dependent element (h5md.mdwn "time-dependent data"): the group `path` holding
/// `step` (int64, [frames]), `time` (double, [frames], unit "s") and `value`
/// ([frames][frameShape...], chunked along frames, attribute `unit`).
///
/// A series either owns its `step`/`time` datasets or shares them, as HDF5 hard links, with a
/// *clock* series sampled at the same instants (H5MD requires this for `image` and `position`).
/// Frame k of a linked series belongs to frame k of its clock, so the clock is appended first.
/// Series are owned by their H5File and live until it is committed or destroyed.
class Series {
public:
    Series(const Series&) = delete;
    Series& operator=(const Series&) = delete;
    ~Series();

    /// Appends one frame of `product(frameShape())` doubles (row-major) at MD step `step` and
    /// time `time` [s]. Not flushed: call flush() when the frame must survive a killed run.
    /// @pre the series is Float64; `step` > the previous step (steps are strictly increasing);
    ///      for a linked series the clock already holds this frame with the same step and time
    /// @throws std::invalid_argument when a precondition is violated, InputError if HDF5 fails
    void append(Index step, double time, const double* values);
    /// As append(Index, double, const double*), checking that `values` holds one frame.
    void append(Index step, double time, std::span<const double> values);
    /// Appends one frame of 32-bit integers. @pre the series is Int32
    void append(Index step, double time, const std::int32_t* values);
    /// As append(Index, double, const std::int32_t*), checking the frame size.
    void append(Index step, double time, std::span<const std::int32_t> values);

    /// Number of frames stored (the length of `value`).
    Index frames() const;
    /// Discards every frame from index `frames` on (resuming from a checkpoint). Truncating a
    /// clock also shortens the step/time its linked series share; truncate those too.
    /// @pre 0 <= frames <= frames()
    void truncate(Index frames);
    /// Number of leading frames whose step is <= `step` (the frames a checkpoint at `step` keeps).
    Index framesUpToStep(Index step) const;
    /// Writes everything appended so far to disk (H5Fflush of the whole file), so that a reader
    /// of a run killed afterwards sees every frame appended before the call.
    void flush();

    /// Object path of the series group, e.g. "/observables/strain".
    const std::string& path() const;
    const Shape& frameShape() const;
    SeriesType type() const;
    /// Number of elements in one frame (1 for a scalar series).
    Index frameSize() const;
    /// The series whose step/time this one shares; null when it owns them (or, for a series
    /// opened for reading whose source is gone, when it is unknown).
    const Series* clock() const;

    /// All steps, oldest first.
    std::vector<Index> steps() const;
    /// All times [s], oldest first.
    std::vector<double> times() const;
    /// All frames as doubles, row-major [frames][frameShape...] (Int32 values are converted).
    std::vector<double> values() const;
    /// Frame `frame` as doubles, row-major. @pre 0 <= frame < frames()
    std::vector<double> frame(Index frame) const;
    /// All frames of an Int32 series, row-major. @pre the series is Int32
    std::vector<std::int32_t> integerValues() const;

private:
    friend class H5File;
    struct Impl;
    explicit Series(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// An HDF5 file (serial HDF5 C API behind a pimpl; no HDF5 type appears here).
///
/// Object paths are '/'-separated and absolute ("/particles/all"); a missing leading '/' is
/// added. Writers create missing groups on demand. Every failure (a file that cannot be created,
/// is missing, is not HDF5 or is truncated; an object that does not exist) throws InputError
/// naming the file, the object and HDF5's own reason; HDF5's error-stack printing is switched off.
/// Every dataset written through this class carries a string attribute "unit" ("1" for
/// dimensionless), and optionally "description".
class H5File {
public:
    /// Creates `finalPath + ".tmp"` (truncating an old one). Nothing appears at `finalPath` until
    /// commit(); destroying the object without commit() removes the temporary file.
    /// @throws InputError naming the path if the file cannot be created
    static H5File create(const std::string& finalPath);
    /// Opens an existing file read-write in place (resuming a run). Destruction or commit()
    /// flushes and closes it; nothing is renamed or removed.
    /// @throws InputError if the file is missing, unwritable, not HDF5, truncated or corrupt
    static H5File openForAppend(const std::string& path);
    /// Opens an existing file read-only.
    /// @throws InputError if the file is missing, not HDF5, truncated or corrupt
    static H5File openReadOnly(const std::string& path);

    H5File(H5File&& other) noexcept;
    H5File& operator=(H5File&& other) noexcept;
    H5File(const H5File&) = delete;
    H5File& operator=(const H5File&) = delete;
    /// Closes the file; a created file that was never committed is removed.
    ~H5File();

    /// Closes every series, flushes and closes the file and, for a created file, renames the
    /// temporary file to the final path (std::rename, atomic on POSIX within one file system).
    /// Afterwards the object is closed and every Series& obtained from it dangles.
    /// @throws InputError if closing or renaming fails (the temporary file is then removed)
    void commit();
    /// Flushes all buffered data and metadata to disk (H5Fflush, global scope).
    void flush();

    /// The path the data ends up at (for a created file: the final path, not the .tmp one).
    const std::string& path() const;
    /// The path of the file currently open on disk (`path() + ".tmp"` before commit()).
    const std::string& openPath() const;
    bool isWritable() const;
    /// True when `objectPath` names an existing group or dataset ("/" always exists).
    bool hasObject(const std::string& objectPath) const;
    /// Creates the group and any missing parents; an existing group is left alone.
    void createGroup(const std::string& groupPath);
    /// Names of the links directly inside the group `groupPath`, in name order.
    std::vector<std::string> childNames(const std::string& groupPath) const;

    /// Writes (or replaces) the attribute `name` on the object `objectPath`; a missing object is
    /// created as a group. Strings are variable-length UTF-8 (what h5py writes for `str`).
    void setAttribute(const std::string& objectPath, const std::string& name,
                      const std::string& value);
    void setAttribute(const std::string& objectPath, const std::string& name, const char* value);
    void setAttribute(const std::string& objectPath, const std::string& name, double value);
    void setAttribute(const std::string& objectPath, const std::string& name, std::int64_t value);
    /// Stored as int64 (exists so that an `int` argument is not ambiguous).
    void setAttribute(const std::string& objectPath, const std::string& name, int value);
    /// Stored as uint64 (seeds use the full 64-bit range).
    void setAttribute(const std::string& objectPath, const std::string& name, std::uint64_t value);
    void setAttribute(const std::string& objectPath, const std::string& name,
                      const std::vector<double>& values);
    void setAttribute(const std::string& objectPath, const std::string& name,
                      const std::vector<std::int64_t>& values);
    void setAttribute(const std::string& objectPath, const std::string& name,
                      const std::vector<std::string>& values);

    bool hasAttribute(const std::string& objectPath, const std::string& name) const;
    /// Reads a string attribute (variable- or fixed-length). @throws InputError if missing or
    /// not a scalar string
    std::string stringAttribute(const std::string& objectPath, const std::string& name) const;
    /// Reads a numeric scalar attribute as double (integers are converted).
    double doubleAttribute(const std::string& objectPath, const std::string& name) const;
    /// Reads an integer scalar attribute. @throws InputError if it is not an integer
    std::int64_t intAttribute(const std::string& objectPath, const std::string& name) const;
    /// Reads an unsigned integer scalar attribute (e.g. the seed).
    std::uint64_t uintAttribute(const std::string& objectPath, const std::string& name) const;
    std::vector<double> doubleVectorAttribute(const std::string& objectPath,
                                              const std::string& name) const;
    std::vector<std::int64_t> intVectorAttribute(const std::string& objectPath,
                                                 const std::string& name) const;
    std::vector<std::string> stringVectorAttribute(const std::string& objectPath,
                                                   const std::string& name) const;

    /// Writes (or replaces) a time-independent dataset of doubles with the given shape,
    /// row-major. `unit` "" is stored as "1" (dimensionless).
    /// @pre values.size() == product(shape)
    void writeDataset(const std::string& datasetPath, std::span<const double> values,
                      const Shape& shape, const std::string& unit,
                      const std::string& description = "");
    /// Writes (or replaces) a time-independent dataset of int64.
    void writeDataset(const std::string& datasetPath, std::span<const std::int64_t> values,
                      const Shape& shape, const std::string& unit,
                      const std::string& description = "");
    /// Writes a matrix as a [rows][cols] dataset (row-major, whatever Eigen's storage order).
    void writeMatrix(const std::string& datasetPath, const Eigen::MatrixXd& matrix,
                     const std::string& unit, const std::string& description = "");
    /// Writes a scalar string dataset (e.g. a configuration text).
    void writeString(const std::string& datasetPath, const std::string& value,
                     const std::string& unit = "", const std::string& description = "");
    /// Writes a 1-D string dataset.
    void writeStrings(const std::string& datasetPath, const std::vector<std::string>& values,
                      const std::string& unit = "", const std::string& description = "");

    /// Shape of an existing dataset.
    Shape datasetShape(const std::string& datasetPath) const;
    /// Reads a numeric dataset as doubles (integers are converted).
    Array<double> readDoubles(const std::string& datasetPath) const;
    /// Reads an integer dataset. @throws InputError if it holds floating-point numbers
    Array<std::int64_t> readInts(const std::string& datasetPath) const;
    /// Reads a 2-D dataset [rows][cols] (a 1-D dataset becomes one column).
    Eigen::MatrixXd readMatrix(const std::string& datasetPath) const;
    std::string readString(const std::string& datasetPath) const;
    std::vector<std::string> readStrings(const std::string& datasetPath) const;

    /// Creates the series `seriesPath`, or opens it if it exists (then continuing at its current
    /// length; a frame left half-written by a killed run is dropped). `unit` "" means "1".
    /// @throws InputError if an existing series has another frame shape or type, or if the file
    ///         is read-only and the series does not exist
    Series& series(const std::string& seriesPath, const Shape& frameShape, const std::string& unit,
                   const std::string& description, SeriesType type = SeriesType::Float64);
    /// As series(), but `step` and `time` are hard links to those of `clock` (same file).
    Series& linkedSeries(const std::string& seriesPath, Series& clock, const Shape& frameShape,
                         const std::string& unit, const std::string& description,
                         SeriesType type = SeriesType::Float64);
    /// Opens an existing series with the shape and type stored in the file (for reading).
    Series& series(const std::string& seriesPath);

private:
    struct Impl;
    explicit H5File(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace core::io
