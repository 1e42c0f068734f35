// SPDX-License-Identifier: MIT
/// H5File and Series on the serial HDF5 C API: RAII handles, error translation, extendable series.
#include "core/io/h5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <utility>

namespace core::io {
namespace {

/// Unit stored for dimensionless quantities (the H5MD units module writes "1").
constexpr const char* kDimensionless = "1";
/// Attribute on a linked series group naming the series whose step/time it shares, so that a
/// resumed run re-links it instead of extending the shared datasets a second time.
constexpr const char* kStepTimeSourceAttribute = "step_time_source";
/// Target size of one chunk of a series' value dataset: whole frames, about 64 KiB, so that a
/// frame of N ≳ 3000 particles is one chunk (formats.md §5.4: 1–4 frames × N) and a scalar
/// series does not pay one chunk per frame.
constexpr Index kTargetChunkBytes = 64 * 1024;
/// Upper bound on the frames in one chunk (scalar series).
constexpr Index kMaxChunkFrames = 8192;
/// Chunk length of the 1-D step and time datasets.
constexpr hsize_t kClockChunk = 1024;
/// zlib level for value datasets: level 1 gets most of the gain of shuffle+deflate on MD data
/// at a fraction of the cost of the default level 6.
constexpr unsigned kDeflateLevel = 1;

/// Owner of one HDF5 identifier; closes it with the matching H5?close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept
        : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_)
    {
    }
    Handle& operator=(Handle&& other) noexcept
    {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, H5I_INVALID_HID);
            closer_ = other.closer_;
        }
        return *this;
    }
    ~Handle() { reset(); }

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    /// Closes now and reports whether HDF5 succeeded (for the file itself, where it matters).
    bool close()
    {
        if (id_ < 0) return true;
        const herr_t status = closer_(id_);
        id_ = H5I_INVALID_HID;
        return status >= 0;
    }
    void reset() { close(); }

private:
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

/// HDF5 prints its error stack to stderr by default; the library must not print (style §3.8).
void silenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

/// HDF5's reason for the last failure, "<API-level description>: <innermost description>",
/// read from the error stack (which every API call resets, so this must run first).
std::string hdf5Reason()
{
    struct Collected {
        std::string innermost;
        std::string outermost;
    } collected;
    auto walker = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
        auto* c = static_cast<Collected*>(data);
        const std::string text = error->desc != nullptr ? error->desc : "";
        if (n == 0) c->innermost = text;
        c->outermost = text;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walker, &collected);
    H5Eclear2(H5E_DEFAULT);
    if (collected.innermost.empty()) return "no HDF5 error detail";
    if (collected.outermost == collected.innermost) return collected.innermost;
    return collected.outermost + ": " + collected.innermost;
}

/// Names the file in every message; `object` may be empty for file-level failures.
[[noreturn]] void fail(const std::string& filePath, const std::string& object,
                       const std::string& what, bool withHdf5Reason = true)
{
    std::string message = "HDF5 file '" + filePath + "'";
    if (!object.empty()) message += ", object '" + object + "'";
    message += ": " + what;
    if (withHdf5Reason) message += " (" + hdf5Reason() + ")";
    throw InputError(message);
}

/// Absolute path without empty components: "a//b/" -> "/a/b", "" -> "/".
std::string normalizePath(const std::string& path)
{
    std::string out;
    std::size_t pos = 0;
    while (pos <= path.size()) {
        const std::size_t end = std::min(path.find('/', pos), path.size());
        if (end > pos) {
            out += '/';
            out.append(path, pos, end - pos);
        }
        pos = end + 1;
    }
    return out.empty() ? "/" : out;
}

std::string joinPath(const std::string& group, const std::string& name)
{
    return group == "/" ? "/" + name : group + "/" + name;
}

std::string parentPath(const std::string& normalized)
{
    const std::size_t slash = normalized.rfind('/');
    return slash == 0 ? "/" : normalized.substr(0, slash);
}

std::string unitOrDimensionless(const std::string& unit)
{
    return unit.empty() ? kDimensionless : unit;
}

Index product(const Shape& shape)
{
    Index n = 1;
    for (Index d : shape) n *= d;
    return n;
}

std::string shapeText(const Shape& shape)
{
    std::string text = "[";
    for (std::size_t i = 0; i < shape.size(); ++i) {
        if (i > 0) text += ',';
        text += std::to_string(shape[i]);
    }
    return text + "]";
}

/// Variable-length UTF-8 string type (h5py's default for Python str).
Handle variableStringType()
{
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    return type;
}

/// Dataspace for a flat vector: simple [n], or null for n = 0 (a zero-sized simple dataspace
/// is not accepted for attributes by every HDF5 release).
Handle vectorSpace(std::size_t n)
{
    if (n == 0) return Handle(H5Screate(H5S_NULL), H5Sclose);
    const hsize_t dims[1] = {n};
    return Handle(H5Screate_simple(1, dims, nullptr), H5Sclose);
}

Index elementCount(hid_t space)
{
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    return n < 0 ? 0 : static_cast<Index>(n);
}

Shape spaceShape(hid_t space)
{
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank <= 0) return {};
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    Shape shape;
    for (hsize_t d : dims) shape.push_back(static_cast<Index>(d));
    return shape;
}

/// Reads the strings of an attribute or dataset whose stored type is `storedType`, variable- or
/// fixed-length. `read(memoryType, buffer)` performs the H5Aread/H5Dread.
template <class Read>
std::vector<std::string> readStringData(hid_t storedType, Index count, Read read)
{
    std::vector<std::string> out;
    if (count == 0) return out;
    const std::size_t n = static_cast<std::size_t>(count);
    if (H5Tis_variable_str(storedType) > 0) {
        Handle memoryType = variableStringType();
        H5Tset_cset(memoryType.get(), H5Tget_cset(storedType));
        std::vector<char*> buffer(n, nullptr);
        if (read(memoryType.get(), buffer.data()) < 0) return {};
        for (char* s : buffer) {
            out.emplace_back(s != nullptr ? s : "");
            if (s != nullptr) H5free_memory(s);
        }
        return out;
    }
    const std::size_t size = H5Tget_size(storedType);
    Handle memoryType(H5Tcopy(storedType), H5Tclose);
    std::vector<char> buffer(n * size, '\0');
    if (read(memoryType.get(), buffer.data()) < 0) return {};
    const bool spacePadded = H5Tget_strpad(storedType) == H5T_STR_SPACEPAD;
    for (std::size_t i = 0; i < n; ++i) {
        std::string s(buffer.data() + i * size, size);
        s.resize(std::min(s.find('\0'), s.size()));
        if (spacePadded) s.erase(s.find_last_not_of(' ') + 1);
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace

struct Series::Impl {
    std::string filePath; ///< for messages
    hid_t file = H5I_INVALID_HID;
    bool writable = false;
    std::string path;
    Shape frameShape;
    SeriesType type = SeriesType::Float64;
    Index frameSize = 1;
    Handle step;
    Handle time;
    Handle value;
    /// The series whose step/time this one shares; null when it owns them.
    Series* clock = nullptr;
    /// True when the series was opened without knowing its clock (appending is refused).
    bool clockUnknown = false;
    Index frames = 0;
    Index lastStep = 0; ///< step of frame frames−1 (valid when frames > 0)
    double lastTime = 0.0;

    [[noreturn]] void failHere(const std::string& what, bool withHdf5Reason = true) const
    {
        fail(filePath, path, what, withHdf5Reason);
    }

    hid_t valueMemoryType() const
    {
        return type == SeriesType::Float64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
    }

    /// Sets the first dimension of `dataset` (rank 1 + frame rank for value, 1 for step/time).
    void resize(hid_t dataset, Index length, bool isValue) const
    {
        std::vector<hsize_t> dims{static_cast<hsize_t>(length)};
        if (isValue) {
            for (Index d : frameShape) dims.push_back(static_cast<hsize_t>(d));
        }
        if (H5Dset_extent(dataset, dims.data()) < 0) failHere("cannot resize to " +
                                                              std::to_string(length) + " frames");
    }

    /// File and memory dataspaces selecting `count` frames from frame `first` (whole frames of
    /// the value dataset when `isValue`, single entries of step/time otherwise).
    std::pair<Handle, Handle> selectRows(hid_t dataset, Index first, Index count, bool isValue) const
    {
        Handle space(H5Dget_space(dataset), H5Sclose);
        std::vector<hsize_t> start{static_cast<hsize_t>(first)};
        std::vector<hsize_t> extent{static_cast<hsize_t>(count)};
        if (isValue) {
            for (Index d : frameShape) {
                start.push_back(0);
                extent.push_back(static_cast<hsize_t>(d));
            }
        }
        if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(),
                                nullptr) < 0) {
            failHere("cannot select frames");
        }
        Handle memory(H5Screate_simple(static_cast<int>(extent.size()), extent.data(), nullptr),
                      H5Sclose);
        return {std::move(space), std::move(memory)};
    }

    /// Writes `count` rows at row `first` of a dataset already large enough.
    void writeRows(hid_t dataset, hid_t memoryType, Index first, Index count, const void* data,
                   bool isValue) const
    {
        const auto [space, memory] = selectRows(dataset, first, count, isValue);
        if (H5Dwrite(dataset, memoryType, memory.get(), space.get(), H5P_DEFAULT, data) < 0) {
            failHere("cannot write frame " + std::to_string(first));
        }
    }

    void readRows(hid_t dataset, hid_t memoryType, Index first, Index count, void* data,
                  bool isValue) const
    {
        if (count == 0) return;
        const auto [space, memory] = selectRows(dataset, first, count, isValue);
        if (H5Dread(dataset, memoryType, memory.get(), space.get(), H5P_DEFAULT, data) < 0) {
            failHere("cannot read frames " + std::to_string(first) + "..+" +
                     std::to_string(count));
        }
    }

    /// Step and time of frame k of this series' clock (or of its own step/time).
    std::pair<Index, double> clockEntry(Index k) const
    {
        const Impl& owner = clock != nullptr ? *clock->impl_ : *this;
        if (k == owner.frames - 1) return {owner.lastStep, owner.lastTime};
        std::int64_t s = 0;
        double t = 0.0;
        readRows(owner.step.get(), H5T_NATIVE_INT64, k, 1, &s, false);
        readRows(owner.time.get(), H5T_NATIVE_DOUBLE, k, 1, &t, false);
        return {s, t};
    }

    /// Re-reads the step and time of the last frame from the file (after opening or truncating).
    void refreshLast()
    {
        if (frames == 0) return;
        const Impl& owner = clock != nullptr ? *clock->impl_ : *this;
        std::int64_t s = 0;
        readRows(owner.step.get(), H5T_NATIVE_INT64, frames - 1, 1, &s, false);
        readRows(owner.time.get(), H5T_NATIVE_DOUBLE, frames - 1, 1, &lastTime, false);
        lastStep = s;
    }

    void append(Index stepValue, double timeValue, const void* values, SeriesType valuesType)
    {
        if (valuesType != type) {
            throw std::invalid_argument("series '" + path + "' stores " +
                                        (type == SeriesType::Float64 ? "doubles" : "int32") +
                                        "; append was called with the other type");
        }
        if (!writable) failHere("the file is open read-only; cannot append", false);
        if (clockUnknown) {
            throw std::invalid_argument("series '" + path + "' was opened for reading; open it "
                                        "with linkedSeries() to append");
        }
        const Index k = frames;
        if (clock == nullptr) {
            if (k > 0 && stepValue <= lastStep) {
                throw std::invalid_argument("series '" + path + "': step " +
                                            std::to_string(stepValue) + " does not follow step " +
                                            std::to_string(lastStep) +
                                            "; steps must increase strictly");
            }
            const std::int64_t s = stepValue;
            resize(step.get(), k + 1, false);
            writeRows(step.get(), H5T_NATIVE_INT64, k, 1, &s, false);
            resize(time.get(), k + 1, false);
            writeRows(time.get(), H5T_NATIVE_DOUBLE, k, 1, &timeValue, false);
        } else {
            const Impl& owner = *clock->impl_;
            if (owner.frames <= k) {
                throw std::invalid_argument(
                    "series '" + path + "' shares step/time with '" + owner.path + "', which has " +
                    std::to_string(owner.frames) + " frames; append frame " + std::to_string(k) +
                    " to the clock first");
            }
            const auto [clockStep, clockTime] = clockEntry(k);
            if (clockStep != stepValue || clockTime != timeValue) {
                throw std::invalid_argument(
                    "series '" + path + "', frame " + std::to_string(k) + ": step " +
                    std::to_string(stepValue) + " does not match step " +
                    std::to_string(clockStep) + " (or the time differs) of its clock '" +
                    owner.path + "'");
            }
        }
        resize(value.get(), k + 1, true);
        writeRows(value.get(), valueMemoryType(), k, 1, values, true);
        frames = k + 1;
        lastStep = stepValue;
        lastTime = timeValue;
    }
};

Series::Series(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Series::~Series() = default;

void Series::append(Index step, double time, const double* values)
{
    impl_->append(step, time, values, SeriesType::Float64);
}

void Series::append(Index step, double time, std::span<const double> values)
{
    if (static_cast<Index>(values.size()) != impl_->frameSize) {
        throw std::invalid_argument("series '" + impl_->path + "': a frame has " +
                                    std::to_string(impl_->frameSize) + " elements, got " +
                                    std::to_string(values.size()));
    }
    append(step, time, values.data());
}

void Series::append(Index step, double time, const std::int32_t* values)
{
    impl_->append(step, time, values, SeriesType::Int32);
}

void Series::append(Index step, double time, std::span<const std::int32_t> values)
{
    if (static_cast<Index>(values.size()) != impl_->frameSize) {
        throw std::invalid_argument("series '" + impl_->path + "': a frame has " +
                                    std::to_string(impl_->frameSize) + " elements, got " +
                                    std::to_string(values.size()));
    }
    append(step, time, values.data());
}

Index Series::frames() const { return impl_->frames; }

void Series::truncate(Index frames)
{
    if (frames < 0 || frames > impl_->frames) {
        throw std::invalid_argument("series '" + impl_->path + "': cannot truncate " +
                                    std::to_string(impl_->frames) + " frames to " +
                                    std::to_string(frames));
    }
    if (!impl_->writable) impl_->failHere("the file is open read-only; cannot truncate", false);
    if (impl_->clock == nullptr) {
        impl_->resize(impl_->step.get(), frames, false);
        impl_->resize(impl_->time.get(), frames, false);
    }
    impl_->resize(impl_->value.get(), frames, true);
    impl_->frames = frames;
    impl_->refreshLast();
}

Index Series::framesUpToStep(Index step) const
{
    const std::vector<Index> all = steps();
    return static_cast<Index>(std::upper_bound(all.begin(), all.end(), step) - all.begin());
}

void Series::flush()
{
    if (H5Fflush(impl_->file, H5F_SCOPE_GLOBAL) < 0) impl_->failHere("cannot flush");
}

const std::string& Series::path() const { return impl_->path; }
const Shape& Series::frameShape() const { return impl_->frameShape; }
SeriesType Series::type() const { return impl_->type; }
Index Series::frameSize() const { return impl_->frameSize; }
const Series* Series::clock() const { return impl_->clock; }

std::vector<Index> Series::steps() const
{
    std::vector<std::int64_t> out(static_cast<std::size_t>(impl_->frames));
    impl_->readRows(impl_->step.get(), H5T_NATIVE_INT64, 0, impl_->frames, out.data(), false);
    return {out.begin(), out.end()};
}

std::vector<double> Series::times() const
{
    std::vector<double> out(static_cast<std::size_t>(impl_->frames));
    impl_->readRows(impl_->time.get(), H5T_NATIVE_DOUBLE, 0, impl_->frames, out.data(), false);
    return out;
}

std::vector<double> Series::values() const
{
    std::vector<double> out(static_cast<std::size_t>(impl_->frames * impl_->frameSize));
    impl_->readRows(impl_->value.get(), H5T_NATIVE_DOUBLE, 0, impl_->frames, out.data(), true);
    return out;
}

std::vector<double> Series::frame(Index frame) const
{
    if (frame < 0 || frame >= impl_->frames) {
        throw std::invalid_argument("series '" + impl_->path + "': frame " +
                                    std::to_string(frame) + " outside [0, " +
                                    std::to_string(impl_->frames) + ")");
    }
    std::vector<double> out(static_cast<std::size_t>(impl_->frameSize));
    impl_->readRows(impl_->value.get(), H5T_NATIVE_DOUBLE, frame, 1, out.data(), true);
    return out;
}

std::vector<std::int32_t> Series::integerValues() const
{
    if (impl_->type != SeriesType::Int32) {
        throw std::invalid_argument("series '" + impl_->path + "' stores doubles, not int32");
    }
    std::vector<std::int32_t> out(static_cast<std::size_t>(impl_->frames * impl_->frameSize));
    impl_->readRows(impl_->value.get(), H5T_NATIVE_INT32, 0, impl_->frames, out.data(), true);
    return out;
}

struct H5File::Impl {
    enum class Mode { Created, Append, ReadOnly };

    Handle file;
    Handle linkCreation; ///< creates intermediate groups
    std::string finalPath;
    std::string openPath;
    Mode mode = Mode::ReadOnly;
    std::map<std::string, std::unique_ptr<Series>> series;

    [[noreturn]] void failAt(const std::string& object, const std::string& what,
                             bool withHdf5Reason = true) const
    {
        fail(openPath, object, what, withHdf5Reason);
    }

    void requireOpen() const
    {
        if (!file.valid()) {
            throw std::logic_error("HDF5 file '" + finalPath + "' is already committed/closed");
        }
    }

    void requireWritable(const std::string& object) const
    {
        requireOpen();
        if (mode == Mode::ReadOnly) failAt(object, "the file is open read-only", false);
    }

    bool exists(const std::string& normalized) const
    {
        if (normalized == "/") return true;
        // H5Lexists needs every parent to exist, so test the prefixes in turn.
        std::size_t pos = 1;
        while (true) {
            const std::size_t slash = normalized.find('/', pos);
            const std::string prefix = normalized.substr(0, slash);
            if (H5Lexists(file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) {
                H5Eclear2(H5E_DEFAULT);
                return false;
            }
            if (slash == std::string::npos) return true;
            pos = slash + 1;
        }
    }

    void ensureGroup(const std::string& normalized)
    {
        if (exists(normalized)) return;
        Handle group(H5Gcreate2(file.get(), normalized.c_str(), linkCreation.get(), H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Gclose);
        if (!group.valid()) failAt(normalized, "cannot create group");
    }

    Handle openObject(const std::string& normalized) const
    {
        requireOpen();
        if (!exists(normalized)) failAt(normalized, "no such object", false);
        Handle object(H5Oopen(file.get(), normalized.c_str(), H5P_DEFAULT), H5Oclose);
        if (!object.valid()) failAt(normalized, "cannot open object");
        return object;
    }

    Handle openDataset(const std::string& normalized) const
    {
        requireOpen();
        if (!exists(normalized)) failAt(normalized, "no such dataset", false);
        Handle dataset(H5Dopen2(file.get(), normalized.c_str(), H5P_DEFAULT), H5Dclose);
        if (!dataset.valid()) failAt(normalized, "cannot open as a dataset");
        return dataset;
    }

    /// Creates (or replaces) attribute `name` on `object` and writes `data` into it.
    void writeAttribute(hid_t object, const std::string& objectName, const std::string& name,
                        hid_t fileType, hid_t memoryType, hid_t space, const void* data) const
    {
        if (H5Aexists(object, name.c_str()) > 0 && H5Adelete(object, name.c_str()) < 0) {
            failAt(objectName, "cannot replace attribute '" + name + "'");
        }
        Handle attribute(
            H5Acreate2(object, name.c_str(), fileType, space, H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose);
        if (!attribute.valid()) failAt(objectName, "cannot create attribute '" + name + "'");
        if (H5Sget_simple_extent_type(space) != H5S_NULL &&
            H5Awrite(attribute.get(), memoryType, data) < 0) {
            failAt(objectName, "cannot write attribute '" + name + "'");
        }
    }

    void writeStringAttribute(hid_t object, const std::string& objectName,
                              const std::string& name, const std::string& value) const
    {
        Handle type = variableStringType();
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        const char* text = value.c_str();
        writeAttribute(object, objectName, name, type.get(), type.get(), space.get(), &text);
    }

    /// Opens `objectPath` for attribute writing, creating it as a group when it is missing.
    Handle attributeTarget(const std::string& objectPath)
    {
        const std::string normalized = normalizePath(objectPath);
        requireWritable(normalized);
        ensureGroup(normalized);
        return openObject(normalized);
    }

    template <class Write>
    void setAttributeWith(const std::string& objectPath, Write write)
    {
        Handle object = attributeTarget(objectPath);
        write(object.get(), normalizePath(objectPath));
    }

    /// Opens attribute `name` of `objectPath` and returns it with its type and element count.
    struct OpenAttribute {
        Handle object;
        Handle attribute;
        Handle type;
        Handle space;
        Index count;
        std::string where;
    };

    OpenAttribute openAttribute(const std::string& objectPath, const std::string& name) const
    {
        const std::string normalized = normalizePath(objectPath);
        OpenAttribute a{openObject(normalized), {}, {}, {}, 0, normalized};
        if (H5Aexists(a.object.get(), name.c_str()) <= 0) {
            failAt(normalized, "no attribute '" + name + "'", false);
        }
        a.attribute = Handle(H5Aopen(a.object.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
        if (!a.attribute.valid()) failAt(normalized, "cannot open attribute '" + name + "'");
        a.type = Handle(H5Aget_type(a.attribute.get()), H5Tclose);
        a.space = Handle(H5Aget_space(a.attribute.get()), H5Sclose);
        a.count = elementCount(a.space.get());
        return a;
    }

    /// Reads a numeric attribute into `out` (count elements) after checking its class.
    template <class T>
    std::vector<T> readNumericAttribute(const std::string& objectPath, const std::string& name,
                                        hid_t memoryType, bool integerRequired,
                                        bool scalarRequired) const
    {
        OpenAttribute a = openAttribute(objectPath, name);
        const H5T_class_t cls = H5Tget_class(a.type.get());
        const bool isInteger = cls == H5T_INTEGER;
        if (!(isInteger || (!integerRequired && cls == H5T_FLOAT))) {
            failAt(a.where, "attribute '" + name + "' is not " +
                                (integerRequired ? "an integer" : "numeric"),
                   false);
        }
        if (scalarRequired && a.count != 1) {
            failAt(a.where, "attribute '" + name + "' has " + std::to_string(a.count) +
                                " elements; a scalar is required",
                   false);
        }
        std::vector<T> out(static_cast<std::size_t>(a.count));
        if (a.count > 0 && H5Aread(a.attribute.get(), memoryType, out.data()) < 0) {
            failAt(a.where, "cannot read attribute '" + name + "'");
        }
        return out;
    }

    std::vector<std::string> readStringAttribute(const std::string& objectPath,
                                                 const std::string& name) const
    {
        OpenAttribute a = openAttribute(objectPath, name);
        if (H5Tget_class(a.type.get()) != H5T_STRING) {
            failAt(a.where, "attribute '" + name + "' is not a string", false);
        }
        const hid_t attribute = a.attribute.get();
        bool ok = true;
        std::vector<std::string> out =
            readStringData(a.type.get(), a.count, [&](hid_t memoryType, void* buffer) {
                const herr_t status = H5Aread(attribute, memoryType, buffer);
                ok = status >= 0;
                return status;
            });
        if (!ok) failAt(a.where, "cannot read attribute '" + name + "'");
        return out;
    }

    /// Creates (replacing) a time-independent dataset, writes it and its unit/description.
    void writeDataset(const std::string& datasetPath, hid_t fileType, hid_t memoryType,
                      hid_t space, const void* data, Index count, const std::string& unit,
                      const std::string& description)
    {
        const std::string normalized = normalizePath(datasetPath);
        requireWritable(normalized);
        if (normalized == "/") failAt(normalized, "the root group cannot be a dataset", false);
        ensureGroup(parentPath(normalized));
        if (exists(normalized) && H5Ldelete(file.get(), normalized.c_str(), H5P_DEFAULT) < 0) {
            failAt(normalized, "cannot replace the existing object");
        }
        Handle dataset(H5Dcreate2(file.get(), normalized.c_str(), fileType, space,
                                  linkCreation.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose);
        if (!dataset.valid()) failAt(normalized, "cannot create dataset");
        if (count > 0 &&
            H5Dwrite(dataset.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
            failAt(normalized, "cannot write dataset");
        }
        writeStringAttribute(dataset.get(), normalized, "unit", unitOrDimensionless(unit));
        if (!description.empty()) {
            writeStringAttribute(dataset.get(), normalized, "description", description);
        }
    }

    Handle shapeSpace(const Shape& shape, Index valueCount, const std::string& normalized) const
    {
        for (Index d : shape) {
            if (d < 0) failAt(normalized, "negative dimension in shape " + shapeText(shape), false);
        }
        if (product(shape) != valueCount) {
            throw std::invalid_argument("dataset '" + normalized + "': shape " + shapeText(shape) +
                                        " needs " + std::to_string(product(shape)) +
                                        " values, got " + std::to_string(valueCount));
        }
        if (shape.empty()) return Handle(H5Screate(H5S_SCALAR), H5Sclose);
        std::vector<hsize_t> dims;
        for (Index d : shape) dims.push_back(static_cast<hsize_t>(d));
        return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                      H5Sclose);
    }

    template <class T>
    Array<T> readNumeric(const std::string& datasetPath, hid_t memoryType,
                         bool integerRequired) const
    {
        const std::string normalized = normalizePath(datasetPath);
        Handle dataset = openDataset(normalized);
        Handle type(H5Dget_type(dataset.get()), H5Tclose);
        const H5T_class_t cls = H5Tget_class(type.get());
        if (!(cls == H5T_INTEGER || (!integerRequired && cls == H5T_FLOAT))) {
            failAt(normalized, integerRequired ? "dataset is not an integer dataset"
                                               : "dataset is not numeric",
                   false);
        }
        Handle space(H5Dget_space(dataset.get()), H5Sclose);
        Array<T> out;
        out.shape = spaceShape(space.get());
        const Index count = elementCount(space.get());
        out.values.resize(static_cast<std::size_t>(count));
        if (count > 0 && H5Dread(dataset.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                 out.values.data()) < 0) {
            failAt(normalized, "cannot read dataset");
        }
        return out;
    }

    std::vector<std::string> readStringDataset(const std::string& datasetPath) const
    {
        const std::string normalized = normalizePath(datasetPath);
        Handle dataset = openDataset(normalized);
        Handle type(H5Dget_type(dataset.get()), H5Tclose);
        if (H5Tget_class(type.get()) != H5T_STRING) {
            failAt(normalized, "dataset does not hold strings", false);
        }
        Handle space(H5Dget_space(dataset.get()), H5Sclose);
        bool ok = true;
        std::vector<std::string> out = readStringData(
            type.get(), elementCount(space.get()), [&](hid_t memoryType, void* buffer) {
                const herr_t status =
                    H5Dread(dataset.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
                ok = status >= 0;
                return status;
            });
        if (!ok) failAt(normalized, "cannot read dataset");
        return out;
    }

    /// Creates an empty extendable 1-D dataset (step or time) with its unit.
    void createClockDataset(const std::string& normalized, hid_t fileType, const char* unit)
    {
        const hsize_t dims[1] = {0};
        const hsize_t maxDims[1] = {H5S_UNLIMITED};
        Handle space(H5Screate_simple(1, dims, maxDims), H5Sclose);
        Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        const hsize_t chunk[1] = {kClockChunk};
        H5Pset_chunk(properties.get(), 1, chunk);
        Handle dataset(H5Dcreate2(file.get(), normalized.c_str(), fileType, space.get(),
                                  linkCreation.get(), properties.get(), H5P_DEFAULT),
                       H5Dclose);
        if (!dataset.valid()) failAt(normalized, "cannot create dataset");
        writeStringAttribute(dataset.get(), normalized, "unit", unit);
    }

    void createValueDataset(const std::string& normalized, const Shape& frameShape,
                            SeriesType type, const std::string& unit,
                            const std::string& description)
    {
        const Index elementBytes = type == SeriesType::Float64 ? 8 : 4;
        const Index frameBytes = product(frameShape) * elementBytes;
        const Index chunkFrames =
            std::clamp<Index>(kTargetChunkBytes / frameBytes, 1, kMaxChunkFrames);
        std::vector<hsize_t> dims{0};
        std::vector<hsize_t> maxDims{H5S_UNLIMITED};
        std::vector<hsize_t> chunk{static_cast<hsize_t>(chunkFrames)};
        for (Index d : frameShape) {
            dims.push_back(static_cast<hsize_t>(d));
            maxDims.push_back(static_cast<hsize_t>(d));
            chunk.push_back(static_cast<hsize_t>(d));
        }
        const int rank = static_cast<int>(dims.size());
        Handle space(H5Screate_simple(rank, dims.data(), maxDims.data()), H5Sclose);
        Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        H5Pset_chunk(properties.get(), rank, chunk.data());
        if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
            H5Pset_shuffle(properties.get());
            H5Pset_deflate(properties.get(), kDeflateLevel);
        }
        const hid_t fileType = type == SeriesType::Float64 ? H5T_IEEE_F64LE : H5T_STD_I32LE;
        Handle dataset(H5Dcreate2(file.get(), normalized.c_str(), fileType, space.get(),
                                  linkCreation.get(), properties.get(), H5P_DEFAULT),
                       H5Dclose);
        if (!dataset.valid()) failAt(normalized, "cannot create dataset");
        writeStringAttribute(dataset.get(), normalized, "unit", unitOrDimensionless(unit));
        if (!description.empty()) {
            writeStringAttribute(dataset.get(), normalized, "description", description);
        }
    }

    /// Opens the step/time/value datasets of an existing series and checks them; `expected`
    /// (shape and type) is checked when given. The frame count is the shortest length.
    std::unique_ptr<Series::Impl> openSeries(const std::string& normalized,
                                             const Shape* expectedShape,
                                             const SeriesType* expectedType)
    {
        auto s = std::make_unique<Series::Impl>();
        s->filePath = openPath;
        s->file = file.get();
        s->writable = mode != Mode::ReadOnly;
        s->path = normalized;
        for (const char* name : {"step", "time", "value"}) {
            if (!exists(joinPath(normalized, name))) {
                failAt(normalized, std::string("not a time-dependent element: no '") + name +
                                       "' dataset",
                       false);
            }
        }
        s->step = openDataset(joinPath(normalized, "step"));
        s->time = openDataset(joinPath(normalized, "time"));
        s->value = openDataset(joinPath(normalized, "value"));

        Handle valueSpace(H5Dget_space(s->value.get()), H5Sclose);
        const Shape valueShape = spaceShape(valueSpace.get());
        if (valueShape.empty()) failAt(normalized, "'value' has no frame dimension", false);
        s->frameShape.assign(valueShape.begin() + 1, valueShape.end());
        s->frameSize = product(s->frameShape);
        Handle valueType(H5Dget_type(s->value.get()), H5Tclose);
        s->type = H5Tget_class(valueType.get()) == H5T_INTEGER ? SeriesType::Int32
                                                               : SeriesType::Float64;
        if (expectedShape != nullptr && *expectedShape != s->frameShape) {
            failAt(normalized, "existing series has frame shape " + shapeText(s->frameShape) +
                                   ", requested " + shapeText(*expectedShape),
                   false);
        }
        if (expectedType != nullptr && *expectedType != s->type) {
            failAt(normalized, "existing series has another value type (int32 vs double)",
                   false);
        }

        auto length = [](hid_t dataset) {
            Handle space(H5Dget_space(dataset), H5Sclose);
            const Shape shape = spaceShape(space.get());
            return shape.empty() ? Index{0} : shape.front();
        };
        s->frames = std::min({length(s->step.get()), length(s->time.get()), valueShape.front()});
        return s;
    }

    Series& registerSeries(const std::string& normalized, std::unique_ptr<Series::Impl> impl)
    {
        auto& slot = series[normalized];
        slot.reset(new Series(std::move(impl)));
        return *slot;
    }

    Series& makeSeries(const std::string& seriesPath, Series* clock, const Shape& frameShape,
                       const std::string& unit, const std::string& description, SeriesType type)
    {
        requireOpen();
        const std::string normalized = normalizePath(seriesPath);
        for (Index d : frameShape) {
            if (d <= 0) {
                throw std::invalid_argument("series '" + normalized + "': frame shape " +
                                            shapeText(frameShape) +
                                            " has a non-positive dimension");
            }
        }
        if (auto found = series.find(normalized); found != series.end()) {
            Series& existing = *found->second;
            if (existing.frameShape() != frameShape || existing.type() != type ||
                existing.impl_->clock != clock) {
                throw std::invalid_argument("series '" + normalized +
                                            "' is already open with another shape, type or clock");
            }
            return existing;
        }
        if (clock != nullptr && clock->impl_->file != file.get()) {
            throw std::invalid_argument("series '" + normalized +
                                        "': its clock belongs to another file");
        }

        if (!exists(normalized)) {
            requireWritable(normalized);
            ensureGroup(normalized);
            if (clock == nullptr) {
                createClockDataset(joinPath(normalized, "step"), H5T_STD_I64LE, kDimensionless);
                createClockDataset(joinPath(normalized, "time"), H5T_IEEE_F64LE, "s");
            } else {
                for (const char* name : {"step", "time"}) {
                    const std::string source = joinPath(clock->path(), name);
                    const std::string target = joinPath(normalized, name);
                    if (H5Lcreate_hard(file.get(), source.c_str(), file.get(), target.c_str(),
                                       H5P_DEFAULT, H5P_DEFAULT) < 0) {
                        failAt(target, "cannot hard-link to '" + source + "'");
                    }
                }
                Handle group = openObject(normalized);
                writeStringAttribute(group.get(), normalized, kStepTimeSourceAttribute,
                                     clock->path());
            }
            createValueDataset(joinPath(normalized, "value"), frameShape, type, unit,
                               description);
        }

        std::unique_ptr<Series::Impl> impl = openSeries(normalized, &frameShape, &type);
        const bool linkedInFile = hasAttributeAt(normalized, kStepTimeSourceAttribute);
        if (clock == nullptr && linkedInFile) {
            failAt(normalized, "the series shares step/time with '" +
                                   readStringAttribute(normalized, kStepTimeSourceAttribute)
                                       .front() +
                                   "'; open it with linkedSeries()",
                   false);
        }
        if (clock != nullptr) {
            if (!linkedInFile ||
                readStringAttribute(normalized, kStepTimeSourceAttribute).front() !=
                    clock->path()) {
                failAt(normalized, "the existing series does not share step/time with '" +
                                       clock->path() + "'",
                       false);
            }
            impl->clock = clock;
            impl->frames = std::min(impl->frames, clock->frames());
        }
        trimToFrames(*impl);
        impl->refreshLast();
        return registerSeries(normalized, std::move(impl));
    }

    /// A run killed between two appends leaves step/time/value of different lengths: drop the
    /// incomplete frame so that every dataset has `frames` rows again.
    void trimToFrames(Series::Impl& s) const
    {
        if (!s.writable) return;
        if (s.clock == nullptr) {
            s.resize(s.step.get(), s.frames, false);
            s.resize(s.time.get(), s.frames, false);
        }
        s.resize(s.value.get(), s.frames, true);
    }

    bool hasAttributeAt(const std::string& normalized, const std::string& name) const
    {
        if (!exists(normalized)) return false;
        Handle object = openObject(normalized);
        const htri_t found = H5Aexists(object.get(), name.c_str());
        if (found < 0) failAt(normalized, "cannot query attribute '" + name + "'");
        return found > 0;
    }

    Series& openExistingSeries(const std::string& seriesPath)
    {
        requireOpen();
        const std::string normalized = normalizePath(seriesPath);
        if (auto found = series.find(normalized); found != series.end()) return *found->second;
        if (!exists(normalized)) failAt(normalized, "no such series", false);
        if (hasAttributeAt(normalized, kStepTimeSourceAttribute)) {
            const std::string source =
                readStringAttribute(normalized, kStepTimeSourceAttribute).front();
            if (exists(normalizePath(source))) {
                Series& clock = openExistingSeries(source);
                std::unique_ptr<Series::Impl> impl = openSeries(normalized, nullptr, nullptr);
                impl->clock = &clock;
                impl->frames = std::min(impl->frames, clock.frames());
                impl->refreshLast();
                return registerSeries(normalized, std::move(impl));
            }
            // The source is gone: readable, but appending would corrupt the shared datasets.
            std::unique_ptr<Series::Impl> impl = openSeries(normalized, nullptr, nullptr);
            impl->clockUnknown = true;
            impl->refreshLast();
            return registerSeries(normalized, std::move(impl));
        }
        std::unique_ptr<Series::Impl> impl = openSeries(normalized, nullptr, nullptr);
        impl->refreshLast();
        return registerSeries(normalized, std::move(impl));
    }

    /// Closes every series; the datasets must be closed before the file for H5Fclose to close it.
    void closeSeries()
    {
        // Linked series point at their clocks: destroy all at once, nobody appends meanwhile.
        series.clear();
    }
};

namespace {

/// Opens `path` with the given access flags, translating HDF5's failure into an InputError
/// that says whether the file is missing or unreadable, locked, or not a valid HDF5 file.
Handle openFile(const std::string& path, unsigned flags, const char* purpose)
{
    silenceHdf5();
    Handle file(H5Fopen(path.c_str(), flags, H5P_DEFAULT), H5Fclose);
    if (file.valid()) return file;
    const std::string reason = hdf5Reason();
    std::string what = std::string("cannot open ") + purpose;
    const bool write = (flags & H5F_ACC_RDWR) != 0;
    if (std::FILE* probe = std::fopen(path.c_str(), write ? "r+b" : "rb"); probe == nullptr) {
        what += ": " + std::string(std::strerror(errno));
    } else {
        std::fclose(probe);
        what += reason.find("unable to lock") != std::string::npos
                    ? ": the file is locked (is another process writing it?)"
                    : ": not a valid HDF5 file (not HDF5, truncated or corrupt)";
    }
    throw InputError("HDF5 file '" + path + "': " + what + " (" + reason + ")");
}

Handle intermediateGroupCreation()
{
    Handle properties(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(properties.get(), 1);
    return properties;
}

} // namespace

H5File::H5File(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

H5File H5File::create(const std::string& finalPath)
{
    silenceHdf5();
    auto impl = std::make_unique<Impl>();
    impl->finalPath = finalPath;
    impl->openPath = finalPath + ".tmp";
    impl->mode = Impl::Mode::Created;
    impl->file = Handle(
        H5Fcreate(impl->openPath.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!impl->file.valid()) {
        fail(impl->openPath, "", "cannot create the temporary file for '" + finalPath + "'");
    }
    impl->linkCreation = intermediateGroupCreation();
    return H5File(std::move(impl));
}

H5File H5File::openForAppend(const std::string& path)
{
    auto impl = std::make_unique<Impl>();
    impl->finalPath = path;
    impl->openPath = path;
    impl->mode = Impl::Mode::Append;
    impl->file = openFile(path, H5F_ACC_RDWR, "for appending");
    impl->linkCreation = intermediateGroupCreation();
    return H5File(std::move(impl));
}

H5File H5File::openReadOnly(const std::string& path)
{
    auto impl = std::make_unique<Impl>();
    impl->finalPath = path;
    impl->openPath = path;
    impl->mode = Impl::Mode::ReadOnly;
    impl->file = openFile(path, H5F_ACC_RDONLY, "for reading");
    impl->linkCreation = intermediateGroupCreation();
    return H5File(std::move(impl));
}

H5File::H5File(H5File&& other) noexcept = default;

H5File& H5File::operator=(H5File&& other) noexcept
{
    if (this != &other) {
        H5File discarded(std::move(*this));
        impl_ = std::move(other.impl_);
    }
    return *this;
}

H5File::~H5File()
{
    if (!impl_ || !impl_->file.valid()) return;
    impl_->closeSeries();
    impl_->file.close();
    if (impl_->mode == Impl::Mode::Created) std::remove(impl_->openPath.c_str());
}

void H5File::commit()
{
    impl_->requireOpen();
    impl_->closeSeries();
    const bool created = impl_->mode == Impl::Mode::Created;
    const bool flushed = impl_->mode == Impl::Mode::ReadOnly ||
                         H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) >= 0;
    const std::string reason = flushed ? std::string() : hdf5Reason();
    const bool closed = impl_->file.close();
    if (!flushed || !closed) {
        if (created) std::remove(impl_->openPath.c_str());
        fail(impl_->openPath, "", "cannot flush and close the file" +
                                      (reason.empty() ? std::string() : " (" + reason + ")"),
             reason.empty());
    }
    if (created && std::rename(impl_->openPath.c_str(), impl_->finalPath.c_str()) != 0) {
        const int error = errno;
        std::remove(impl_->openPath.c_str());
        fail(impl_->openPath, "",
             "cannot rename to '" + impl_->finalPath + "': " + std::strerror(error), false);
    }
}

void H5File::flush()
{
    impl_->requireOpen();
    if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0) impl_->failAt("", "cannot flush");
}

const std::string& H5File::path() const { return impl_->finalPath; }
const std::string& H5File::openPath() const { return impl_->openPath; }
bool H5File::isWritable() const
{
    return impl_->file.valid() && impl_->mode != Impl::Mode::ReadOnly;
}

bool H5File::hasObject(const std::string& objectPath) const
{
    impl_->requireOpen();
    return impl_->exists(normalizePath(objectPath));
}

void H5File::createGroup(const std::string& groupPath)
{
    const std::string normalized = normalizePath(groupPath);
    impl_->requireWritable(normalized);
    impl_->ensureGroup(normalized);
}

std::vector<std::string> H5File::childNames(const std::string& groupPath) const
{
    const std::string normalized = normalizePath(groupPath);
    Handle group = impl_->openObject(normalized);
    H5G_info_t info{};
    if (H5Gget_info(group.get(), &info) < 0) impl_->failAt(normalized, "not a group");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        const ssize_t length = H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC,
                                                  i, nullptr, 0, H5P_DEFAULT);
        if (length < 0) impl_->failAt(normalized, "cannot list the group");
        std::string name(static_cast<std::size_t>(length) + 1, '\0');
        H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                           name.size(), H5P_DEFAULT);
        name.resize(static_cast<std::size_t>(length));
        names.push_back(std::move(name));
    }
    return names;
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::string& value)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        impl_->writeStringAttribute(object, where, name, value);
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          const char* value)
{
    setAttribute(objectPath, name, std::string(value));
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name, double value)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        impl_->writeAttribute(object, where, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                              space.get(), &value);
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          std::int64_t value)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        impl_->writeAttribute(object, where, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(),
                              &value);
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name, int value)
{
    setAttribute(objectPath, name, static_cast<std::int64_t>(value));
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          std::uint64_t value)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        impl_->writeAttribute(object, where, name, H5T_STD_U64LE, H5T_NATIVE_UINT64,
                              space.get(), &value);
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::vector<double>& values)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        Handle space = vectorSpace(values.size());
        impl_->writeAttribute(object, where, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                              space.get(), values.data());
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::vector<std::int64_t>& values)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        Handle space = vectorSpace(values.size());
        impl_->writeAttribute(object, where, name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(),
                              values.data());
    });
}

void H5File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::vector<std::string>& values)
{
    impl_->setAttributeWith(objectPath, [&](hid_t object, const std::string& where) {
        std::vector<const char*> texts;
        for (const auto& v : values) texts.push_back(v.c_str());
        Handle type = variableStringType();
        Handle space = vectorSpace(values.size());
        impl_->writeAttribute(object, where, name, type.get(), type.get(), space.get(),
                              texts.data());
    });
}

bool H5File::hasAttribute(const std::string& objectPath, const std::string& name) const
{
    impl_->requireOpen();
    return impl_->hasAttributeAt(normalizePath(objectPath), name);
}

std::string H5File::stringAttribute(const std::string& objectPath, const std::string& name) const
{
    const std::vector<std::string> values = impl_->readStringAttribute(objectPath, name);
    if (values.size() != 1) {
        impl_->failAt(normalizePath(objectPath),
                      "attribute '" + name + "' has " + std::to_string(values.size()) +
                          " strings; one is required",
                      false);
    }
    return values.front();
}

double H5File::doubleAttribute(const std::string& objectPath, const std::string& name) const
{
    return impl_->readNumericAttribute<double>(objectPath, name, H5T_NATIVE_DOUBLE, false, true)
        .front();
}

std::int64_t H5File::intAttribute(const std::string& objectPath, const std::string& name) const
{
    return impl_->readNumericAttribute<std::int64_t>(objectPath, name, H5T_NATIVE_INT64, true,
                                                     true)
        .front();
}

std::uint64_t H5File::uintAttribute(const std::string& objectPath, const std::string& name) const
{
    return impl_->readNumericAttribute<std::uint64_t>(objectPath, name, H5T_NATIVE_UINT64, true,
                                                      true)
        .front();
}

std::vector<double> H5File::doubleVectorAttribute(const std::string& objectPath,
                                                  const std::string& name) const
{
    return impl_->readNumericAttribute<double>(objectPath, name, H5T_NATIVE_DOUBLE, false, false);
}

std::vector<std::int64_t> H5File::intVectorAttribute(const std::string& objectPath,
                                                     const std::string& name) const
{
    return impl_->readNumericAttribute<std::int64_t>(objectPath, name, H5T_NATIVE_INT64, true,
                                                     false);
}

std::vector<std::string> H5File::stringVectorAttribute(const std::string& objectPath,
                                                       const std::string& name) const
{
    return impl_->readStringAttribute(objectPath, name);
}

void H5File::writeDataset(const std::string& datasetPath, std::span<const double> values,
                          const Shape& shape, const std::string& unit,
                          const std::string& description)
{
    const Index count = static_cast<Index>(values.size());
    Handle space = impl_->shapeSpace(shape, count, normalizePath(datasetPath));
    impl_->writeDataset(datasetPath, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(),
                        values.data(), count, unit, description);
}

void H5File::writeDataset(const std::string& datasetPath, std::span<const std::int64_t> values,
                          const Shape& shape, const std::string& unit,
                          const std::string& description)
{
    const Index count = static_cast<Index>(values.size());
    Handle space = impl_->shapeSpace(shape, count, normalizePath(datasetPath));
    impl_->writeDataset(datasetPath, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(),
                        values.data(), count, unit, description);
}

void H5File::writeMatrix(const std::string& datasetPath, const Eigen::MatrixXd& matrix,
                         const std::string& unit, const std::string& description)
{
    // Eigen stores column-major; HDF5 datasets are C-ordered [rows][cols].
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rowMajor = matrix;
    const auto count = static_cast<std::size_t>(rowMajor.size());
    writeDataset(datasetPath, std::span<const double>(rowMajor.data(), count),
                 Shape{matrix.rows(), matrix.cols()}, unit, description);
}

void H5File::writeString(const std::string& datasetPath, const std::string& value,
                         const std::string& unit, const std::string& description)
{
    Handle type = variableStringType();
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    const char* text = value.c_str();
    impl_->writeDataset(datasetPath, type.get(), type.get(), space.get(), &text, 1, unit,
                        description);
}

void H5File::writeStrings(const std::string& datasetPath, const std::vector<std::string>& values,
                          const std::string& unit, const std::string& description)
{
    std::vector<const char*> texts;
    for (const auto& v : values) texts.push_back(v.c_str());
    Handle type = variableStringType();
    const hsize_t dims[1] = {values.size()};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    impl_->writeDataset(datasetPath, type.get(), type.get(), space.get(), texts.data(),
                        static_cast<Index>(values.size()), unit, description);
}

Shape H5File::datasetShape(const std::string& datasetPath) const
{
    Handle dataset = impl_->openDataset(normalizePath(datasetPath));
    Handle space(H5Dget_space(dataset.get()), H5Sclose);
    return spaceShape(space.get());
}

Array<double> H5File::readDoubles(const std::string& datasetPath) const
{
    return impl_->readNumeric<double>(datasetPath, H5T_NATIVE_DOUBLE, false);
}

Array<std::int64_t> H5File::readInts(const std::string& datasetPath) const
{
    return impl_->readNumeric<std::int64_t>(datasetPath, H5T_NATIVE_INT64, true);
}

Eigen::MatrixXd H5File::readMatrix(const std::string& datasetPath) const
{
    const Array<double> array = readDoubles(datasetPath);
    Index rows = 1;
    Index cols = 1;
    if (array.shape.size() == 1) {
        rows = array.shape[0];
    } else if (array.shape.size() == 2) {
        rows = array.shape[0];
        cols = array.shape[1];
    } else if (!array.shape.empty()) {
        impl_->failAt(normalizePath(datasetPath),
                      "dataset has shape " + shapeText(array.shape) + "; a matrix is 1-D or 2-D",
                      false);
    }
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    return Eigen::Map<const RowMajor>(array.values.data(), rows, cols);
}

std::string H5File::readString(const std::string& datasetPath) const
{
    const std::vector<std::string> values = impl_->readStringDataset(datasetPath);
    if (values.size() != 1) {
        impl_->failAt(normalizePath(datasetPath),
                      "dataset holds " + std::to_string(values.size()) +
                          " strings; one is required",
                      false);
    }
    return values.front();
}

std::vector<std::string> H5File::readStrings(const std::string& datasetPath) const
{
    return impl_->readStringDataset(datasetPath);
}

Series& H5File::series(const std::string& seriesPath, const Shape& frameShape,
                       const std::string& unit, const std::string& description, SeriesType type)
{
    return impl_->makeSeries(seriesPath, nullptr, frameShape, unit, description, type);
}

Series& H5File::linkedSeries(const std::string& seriesPath, Series& clock,
                             const Shape& frameShape, const std::string& unit,
                             const std::string& description, SeriesType type)
{
    return impl_->makeSeries(seriesPath, &clock, frameShape, unit, description, type);
}

Series& H5File::series(const std::string& seriesPath)
{
    return impl_->openExistingSeries(seriesPath);
}

} // namespace core::io
